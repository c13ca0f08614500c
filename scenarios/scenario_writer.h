// A scenario back to YAML: the file `LoadScenarioFile` reads into the same ScenarioSpec (every
// field, numbers to the last bit, paths absolute). `wrft scenarios show` prints it, so that one
// instance of a family can be copied, edited and run on its own.
#pragma once

#include <string>

#include "scenarios/scenario.h"

namespace wrft::scenarios {

// `source`, `family` and `family_index` are not scenario fields; they become comments at the top.
std::string ScenarioToYaml(const ScenarioSpec& scenario);

}  // namespace wrft::scenarios
