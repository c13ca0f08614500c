// `wrft collect` on the command line.
#pragma once

#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace wrft::harness {

// Registers the verb; the returned function runs it when it was chosen (else returns -1).
std::function<int()> AddCollectCommand(CLI::App& app, const std::string& self_exe);

}  // namespace wrft::harness
