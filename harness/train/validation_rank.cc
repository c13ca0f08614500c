#include "harness/train/validation_rank.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace wrft::train {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json ReadSummary(const std::string& run_dir) {
  const fs::path path = fs::path(run_dir) / "summary.json";
  std::ifstream in(path);
  if (!in) {
    throw std::invalid_argument("wrft average --validation: " + path.string() +
                                " does not exist (is '" + run_dir + "' a wrft run folder?)");
  }
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::invalid_argument("wrft average --validation: " + path.string() +
                                " is not valid JSON: " + e.what());
  }
}

template <typename T>
T Field(const json& j, const std::string& key, const std::string& run_dir) {
  const json::json_pointer pointer("/" + key);
  if (!j.contains(pointer)) {
    throw std::invalid_argument("wrft average --validation: " + run_dir +
                                "/summary.json has no field '" + key + "'");
  }
  try {
    return j.at(pointer).get<T>();
  } catch (const json::exception&) {
    throw std::invalid_argument("wrft average --validation: " + run_dir + "/summary.json: '" +
                                key + "' has the wrong type");
  }
}

}  // namespace

std::vector<ValidationScore> RankByValidation(const std::vector<std::string>& checkpoints,
                                              const std::vector<std::string>& run_dirs) {
  if (run_dirs.size() != checkpoints.size()) {
    throw std::invalid_argument("wrft average --validation: " + std::to_string(run_dirs.size()) +
                                " run folders for " + std::to_string(checkpoints.size()) +
                                " checkpoints; give one run per checkpoint, in the same order");
  }
  std::vector<ValidationScore> scores;
  std::string suite, mode;
  int64_t seed = 0;
  for (size_t i = 0; i < checkpoints.size(); ++i) {
    const std::string& dir = run_dirs[i];
    const json s = ReadSummary(dir);
    const auto planned = Field<int64_t>(s, "scenarios_planned", dir);
    const auto finished = Field<int64_t>(s, "scenarios_finished", dir);
    if (finished != planned) {
      throw std::invalid_argument("wrft average --validation: " + dir + " is unfinished (" +
                                  std::to_string(finished) + " of " + std::to_string(planned) +
                                  " scenarios); complete it with `wrft run ... --resume`");
    }
    const auto failed = Field<int64_t>(s, "mean/failed_scenarios", dir);
    if (failed != 0) {
      throw std::invalid_argument("wrft average --validation: " + dir + " has " +
                                  std::to_string(failed) +
                                  " failed scenarios; its mean is not comparable to the others'");
    }
    const std::string policy = Field<std::string>(s, "policy", dir);
    const std::string expected = "worldrft:" + fs::path(checkpoints[i]).filename().string();
    if (policy != expected) {
      throw std::invalid_argument("wrft average --validation: " + dir + " ran policy '" + policy +
                                  "', not '" + expected + "' (checkpoint " +
                                  std::to_string(i + 1) + ", " + checkpoints[i] + ")");
    }
    const std::string run_suite = Field<std::string>(s, "suite", dir);
    const std::string run_mode = Field<std::string>(s, "mode", dir);
    const auto run_seed = Field<int64_t>(s, "seed", dir);
    if (i == 0) {
      suite = run_suite;
      mode = run_mode;
      seed = run_seed;
    } else if (run_suite != suite || run_mode != mode || run_seed != seed) {
      throw std::invalid_argument(
          "wrft average --validation: " + dir + " ran suite '" + run_suite + "', mode '" +
          run_mode + "', seed " + std::to_string(run_seed) + "; " + run_dirs[0] + " ran '" +
          suite + "', '" + mode + "', seed " + std::to_string(seed) +
          ": rank on runs of one suite, mode and seed");
    }
    scores.push_back({checkpoints[i], dir, Field<double>(s, "mean/score", dir),
                      Field<double>(s, "mean/epdms", dir)});
  }
  std::stable_sort(scores.begin(), scores.end(),
                   [](const ValidationScore& a, const ValidationScore& b) { return a.pdms > b.pdms; });
  return scores;
}

}  // namespace wrft::train
