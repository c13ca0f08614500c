// `wrft doctor` check of LibTorch; torch headers stay in model/ sources.
#pragma once

#include <string>

#include "core/probe.h"

namespace wrft::model {

// A small MLP forward and backward pass on CPU; checks the loss is finite and every parameter
// received a finite, non-zero gradient.
ProbeResult ProbeTorch();
std::string TorchVersion();

// The file (symlinks resolved) of the BLAS that LibTorch's matrix products call (its sgemm_), or
// "" where none is loaded.
std::string BlasLibraryPath();
// Fails on the reference BLAS (Debian's default libblas.so.3), which makes WorldRFT about 5x
// slower than OpenBLAS; says how to switch.
ProbeResult ProbeBlas();

}  // namespace wrft::model
