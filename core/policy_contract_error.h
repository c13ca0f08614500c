// A policy that breaks its own contract (a TorchScript model returning the wrong shape, or whose
// forward does not take the documented arguments): every scenario would fail the same way, so the
// suite runner records the scenario as failed and stops the run instead of going on.
#pragma once

#include <stdexcept>

namespace wrft {

class PolicyContractError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wrft
