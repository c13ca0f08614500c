// `wrft average`: one checkpoint whose parameters and floating-point buffers are the element-wise
// mean of several checkpoints of one architecture (a uniform "model soup": fine-tuning runs from
// one initialisation, e.g. `wrft rft` with different seeds, averaged to cancel what each seed's
// states and samples did alone; docs/worldrft.md, "Averaging seeds"). Integer buffers and the
// config are the first checkpoint's; no optimizer state is written.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace wrft::train {

struct AverageOptions {
  std::vector<std::string> inputs;  // at least two checkpoints, one architecture
  std::string out_path;
};

// Throws std::invalid_argument (fewer than two inputs) or model::CheckpointError (a file that
// does not load, or whose architecture differs from the first's, naming it).
int RunAverage(const AverageOptions& options, std::ostream& out);

}  // namespace wrft::train
