// `wrft doctor` check of LibTorch; torch headers stay in model/ sources.
#pragma once

#include <string>

#include "core/probe.h"

namespace wrft::model {

// A small MLP forward and backward pass on CPU; checks the loss is finite and every parameter
// received a finite, non-zero gradient.
ProbeResult ProbeTorch();
std::string TorchVersion();

}  // namespace wrft::model
