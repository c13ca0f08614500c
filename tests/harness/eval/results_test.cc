// Results on disk that cannot be poisoned: an unreadable episode file is reported and skipped, so
// --resume reruns its scenario instead of failing forever.
#include "harness/eval/results.h"
#include "harness/eval/shard.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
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

namespace wrft::harness {
namespace {

// --shard auto: the scheduler's variables, first match wins, one clear error when none is set.
TEST(AutoShard, ReadsSlurmKubernetesOrWrftShard) {
  for (const char* v : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN",
                        "JOB_COMPLETION_INDEX", "WRFT_SHARD_COUNT", "WRFT_SHARD"})
    unsetenv(v);
  try {
    AutoShard();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SLURM_ARRAY_TASK_ID"), std::string::npos);
  }
  setenv("WRFT_SHARD", "1/3", 1);
  EXPECT_EQ(AutoShard(), std::make_pair(1, 3));
  setenv("JOB_COMPLETION_INDEX", "2", 1);
  EXPECT_THROW(AutoShard(), std::invalid_argument);  // no WRFT_SHARD_COUNT
  setenv("WRFT_SHARD_COUNT", "4", 1);
  EXPECT_EQ(AutoShard(), std::make_pair(2, 4));
  setenv("SLURM_ARRAY_TASK_ID", "8", 1);  // --array=5-9: ids 5..9, 5 tasks
  setenv("SLURM_ARRAY_TASK_MIN", "5", 1);
  setenv("SLURM_ARRAY_TASK_COUNT", "5", 1);
  EXPECT_EQ(ParseShard("auto"), std::make_pair(3, 5));
  setenv("SLURM_ARRAY_TASK_COUNT", "3", 1);  // id 8 - 5 = 3 is not below 3
  EXPECT_THROW(AutoShard(), std::invalid_argument);
  for (const char* v : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN",
                        "JOB_COMPLETION_INDEX", "WRFT_SHARD_COUNT", "WRFT_SHARD"})
    unsetenv(v);
}

}  // namespace
}  // namespace wrft::harness
