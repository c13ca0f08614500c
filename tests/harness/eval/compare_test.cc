// `wrft compare` into a folder that already holds an earlier comparison: the pictures it writes
// are those of the scenarios its compare.md shows, and no earlier picture stays beside them.
#include "harness/eval/compare.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

namespace wrft::harness {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A run folder with what compare reads: summary.json and one episode file per scenario.
void WriteRun(const fs::path& dir, const std::string& policy,
              const std::map<std::string, double>& pdms_by_scenario) {
  fs::create_directories(dir / "episodes");
  json summary = {{"policy", policy}, {"mode", "closed-loop-nonreactive"}, {"suite", "test"}};
  double sum = 0;
  for (const auto& [name, pdms] : pdms_by_scenario) {
    summary["per_scenario_mean_pdms"][name] = pdms;
    sum += pdms;
    const json episode = {{"scenario", name},
                          {"ok", true},
                          {"windows", json::array()},
                          {"bev_png_base64", "iVBORw0KGgo="}};  // the PNG signature
    std::ofstream(dir / "episodes" / (name + ".json")) << episode.dump();
  }
  summary["mean"]["score"] = sum / pdms_by_scenario.size();
  std::ofstream(dir / "summary.json") << summary.dump();
}

std::set<std::string> Files(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& f : fs::directory_iterator(dir)) names.insert(f.path().filename().string());
  return names;
}

TEST(Compare, ASecondCompareIntoTheSameFolderLeavesOnlyItsOwnPictures) {
  const fs::path root =
      fs::temp_directory_path() / ("wrft_compare_test_" + std::to_string(getpid()));
  fs::remove_all(root);
  WriteRun(root / "a", "first", {{"s1", 0.5}, {"s2", 0.7}, {"s3", 0.9}});
  WriteRun(root / "b", "second", {{"s1", 0.9}, {"s2", 0.7}, {"s3", 0.9}});
  WriteRun(root / "c", "third", {{"s1", 0.5}, {"s2", 0.7}, {"s3", 0.4}});
  const fs::path out = root / "out";
  std::ostringstream log;

  CompareOptions options;
  options.out_dir = out.string();
  options.run_dirs = {(root / "a").string(), (root / "b").string()};
  CompareResult first = CompareRuns(options, log);
  EXPECT_EQ(first.changed_scenarios, std::vector<std::string>{"s1"});
  EXPECT_EQ(Files(out / "changed"), (std::set<std::string>{"s1_1.png", "s1_2.png"}));
  std::ofstream(out / "notes.txt") << "the user's own file";

  options.run_dirs = {(root / "a").string(), (root / "c").string()};
  CompareResult second = CompareRuns(options, log);
  EXPECT_EQ(second.changed_scenarios, std::vector<std::string>{"s3"});
  EXPECT_EQ(Files(out / "changed"), (std::set<std::string>{"s3_1.png", "s3_2.png"}));
  std::ifstream png(out / "changed" / "s3_2.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(png)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_TRUE(fs::exists(out / "notes.txt"));  // only changed/ is compare's to empty
  std::ifstream md(out / "compare.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("changed/s3_2.png"), std::string::npos);
  EXPECT_EQ(text.find("changed/s1_"), std::string::npos);
  fs::remove_all(root);
}

}  // namespace
}  // namespace wrft::harness
