// `wrft train` and `wrft train-geometry` on the command line.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace wrft::harness {

// Register the verbs; each returned function runs its verb when it was chosen (else returns -1).
std::function<int()> AddTrainCommand(CLI::App& app);
std::function<int()> AddTrainGeometryCommand(CLI::App& app);
std::function<int()> AddTrainVarianceCommand(CLI::App& app);
std::function<int()> AddTrainLeadCommand(CLI::App& app);
std::function<int()> AddRftCommand(CLI::App& app);
std::function<int()> AddAverageCommand(CLI::App& app);

}  // namespace wrft::harness
