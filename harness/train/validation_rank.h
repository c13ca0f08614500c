// Ranking checkpoints by their runs on a validation suite, for `wrft average --best K`: the K
// seeds of an RFT recipe with the highest validation PDMS, chosen before any test suite is run.
#pragma once

#include <string>
#include <vector>

namespace wrft::train {

struct ValidationScore {
  std::string checkpoint;  // as given
  std::string run_dir;     // its `wrft run` folder on the validation suite
  double pdms = 0.0;       // the run's mean PDMS over its windows
  double epdms = 0.0;
};

// Pairs checkpoints[i] with run_dirs[i] and sorts by PDMS, highest first (ties keep the given
// order). Throws std::invalid_argument naming the folder (and the field) when the counts differ,
// a folder has no readable summary.json, a run is unfinished or has failed scenarios, its policy
// is not worldrft with that checkpoint's file name, or its suite, mode or seed differ from the
// first run's.
std::vector<ValidationScore> RankByValidation(const std::vector<std::string>& checkpoints,
                                              const std::vector<std::string>& run_dirs);

}  // namespace wrft::train
