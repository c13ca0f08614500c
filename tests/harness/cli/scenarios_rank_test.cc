// `wrft scenarios rank`: difficulty from reference runs' per-scenario PDMS, the tagged and hard
// suites it writes, and the suite entries' tags they rely on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/cli/scenarios_command.h"
#include "scenarios/scenario_loader.h"

namespace wrft::harness {
namespace {

namespace fs = std::filesystem;

TEST(ScenariosRank, HardestFirstTaggedByTercileAndLoadableAgain) {
  const fs::path dir = fs::temp_directory_path() / ("wrft_rank_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string families = scenarios::ScenariosDir() + "/families";
  {
    std::ofstream(dir / "pool.yaml") << "name: pool\nfamilies:\n  - {file: " << families
                                     << "/cut_in.yaml, count: 6, first_index: 300}\n";
  }
  // Two reference runs: cut_in_302 is hardest (PDMS 0.1 and 0.3), cut_in_304 failed in one.
  const double a[] = {0.9, 0.8, 0.1, 0.7, 0.6, 1.0}, b[] = {0.9, 0.6, 0.3, 0.7, 0.0, 1.0};
  for (int r = 0; r < 2; ++r) {
    nlohmann::json per = nlohmann::json::object();
    for (int i = 0; i < 6; ++i) {
      if (r == 1 && i == 4) continue;  // failed: counts as 0
      per["cut_in_30" + std::to_string(i)] = (r == 0 ? a : b)[i];
    }
    fs::create_directories(dir / ("run" + std::to_string(r)));
    std::ofstream(dir / ("run" + std::to_string(r)) / "summary.json")
        << nlohmann::json{{"policy", r == 0 ? "pdm-closed" : "constant-velocity"},
                          {"mode", "closed-loop-reactive"},
                          {"per_scenario_mean_pdms", per}}
               .dump();
  }
  std::ostringstream log;
  ASSERT_EQ(RunScenariosRank((dir / "pool.yaml").string(),
                             {(dir / "run0").string(), (dir / "run1").string()}, 2,
                             (dir / "tagged.yaml").string(), (dir / "hard.yaml").string(), log),
            0);
  const scenarios::SuiteSpec hard = scenarios::LoadSuite((dir / "hard.yaml").string());
  ASSERT_EQ(hard.scenarios.size(), 2u);
  EXPECT_EQ(hard.scenarios[0].name, "cut_in_302");  // difficulty 0.8
  EXPECT_EQ(hard.scenarios[1].name, "cut_in_304");  // 1 - (0.6 + 0) / 2 = 0.7
  EXPECT_EQ(hard.scenarios[0].tags.back(), "difficulty_hard");
  const scenarios::SuiteSpec tagged = scenarios::LoadSuite((dir / "tagged.yaml").string());
  ASSERT_EQ(tagged.scenarios.size(), 6u);
  EXPECT_EQ(tagged.scenarios[0].name, "cut_in_300");  // suite order kept
  EXPECT_EQ(tagged.scenarios[5].tags.back(), "difficulty_easy");  // 1.0 and 1.0
  EXPECT_EQ(tagged.scenarios[1].tags.back(), "difficulty_medium");  // 0.3
  // The same instance as the pool's: same seed.
  EXPECT_EQ(tagged.scenarios[2].seed, scenarios::LoadSuite((dir / "pool.yaml").string()).scenarios[2].seed);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wrft::harness
