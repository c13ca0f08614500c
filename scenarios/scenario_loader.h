// YAML loading of scenarios, families and suites, with every field validated. Errors name the
// file, the line, the field and the valid choices, e.g.
//   "scenarios/suites/smoke.yaml:12: ego.start.speed_mps: expected a number, got 'fast'".
// Paths inside a file are relative to that file's folder.
#pragma once

#include <stdexcept>
#include <string>

#include "scenarios/scenario.h"

namespace wrft::scenarios {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

ScenarioSpec LoadScenarioFile(const std::string& path);
// A family: `base` (a scenario) + `vary` (dotted field -> [low, high]) + `count`; scenario i gets
// seed seed_base + i and each varied number drawn uniformly from its range with that seed. A suite
// takes instances first_index .. first_index + count - 1 (named <family>_<i>).
std::vector<ScenarioSpec> LoadFamilyFile(const std::string& path, int count_override = -1,
                                         int first_index = 0);
// A suite: `name`, then any of `include` (suite files whose scenarios come first, in order, each
// with its own `mode`), `scenarios` (scenario files) and `families` ({file, count, first_index,
// tags}); `mode` sets every scenario's mode, the included ones' too. A suite that includes itself,
// directly or not, and a name that appears twice (across includes too) are errors.
// limit > 0: only the first `limit` scenarios are built (entries are still all checked). A suite
// listing more than 100,000 scenarios in all, with its includes, is refused before any is built.
SuiteSpec LoadSuiteFile(const std::string& path, int limit = 0);
// A suite by name from the shipped folder (smoke, navmini, hard), or a path to a suite file.
SuiteSpec LoadSuite(const std::string& name_or_path, int limit = 0);
// The scenario called `name` in that suite; throws naming the suite and how to list it.
ScenarioSpec FindScenarioInSuite(const std::string& suite, const std::string& name);
// The shipped scenarios/ folder (compiled in; WRFT_SCENARIOS_DIR overrides).
std::string ScenariosDir();

}  // namespace wrft::scenarios
