// Results on disk that cannot be poisoned: an unreadable episode file is reported and skipped, so
// --resume reruns its scenario instead of failing forever.
#include "harness/eval/results.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace wrft::harness {
namespace {

namespace fs = std::filesystem;

TEST(Results, AnUnreadableEpisodeFileCountsAsNotRun) {
  const fs::path dir = fs::temp_directory_path() / ("wrft_results_test_" + std::to_string(getpid()));
  fs::create_directories(dir / "episodes");
  EpisodeResult good;
  good.scenario = "cut_in_000";
  good.family = "cut_in";
  WriteEpisode(dir.string(), 0, good, {});
  // A file cut short (what a crash mid-write left behind before writes were atomic).
  std::ofstream(dir / "episodes" / "0001_cut_in_001.json") << "{\"index\": 1, \"scenario\": \"cut";
  std::ofstream(dir / "episodes" / "0002_cut_in_002.json") << "{\"index\": 2}";  // no scenario
  testing::internal::CaptureStderr();
  const std::set<std::string> done = FinishedScenarios(dir.string());
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(done, std::set<std::string>{"cut_in_000"});
  EXPECT_NE(log.find("skipping unreadable episode file"), std::string::npos) << log;
  EXPECT_NE(log.find("0001_cut_in_001.json"), std::string::npos) << log;
  // Finalize still writes the tables from what is readable.
  const RunTotals totals = Finalize(dir.string());
  EXPECT_EQ(totals.finished, 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wrft::harness
