// `wrft average`: one checkpoint whose parameters and floating-point buffers are the element-wise
// mean of several checkpoints of one architecture (a uniform "model soup": fine-tuning runs from
// one initialisation, e.g. `wrft rft` with different seeds, averaged to cancel what each seed's
// states and samples did alone; docs/worldrft.md, "Averaging seeds"). Integer buffers and the
// config are the first checkpoint's; no optimizer state is written. With --best K and one
// validation run per input (`wrft run` folders of one suite, e.g. navval), only the K inputs with
// the highest validation PDMS are averaged (K = 1: the best alone). What was averaged, and the
// ranking, go to <out stem>.average.json beside the checkpoint.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace wrft::train {

struct AverageOptions {
  std::vector<std::string> inputs;  // at least two checkpoints, one architecture
  std::string out_path;
  std::vector<std::string> validation_runs;  // one `wrft run` folder per input (with best)
  int best = 0;                              // > 0: average the best K by validation PDMS
};

// Throws std::invalid_argument (fewer than two inputs; --best without one validation run per
// input, or outside 1..inputs; a validation run RankByValidation refuses) or
// model::CheckpointError (a file that does not load, or whose architecture differs from the
// first's, naming it).
int RunAverage(const AverageOptions& options, std::ostream& out);

}  // namespace wrft::train
