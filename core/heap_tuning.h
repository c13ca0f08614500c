// glibc allocator settings of every wrft process that moves big buffers each step (LibTorch's
// per-step tensors, rendered frames): freed memory stays in the heap instead of going back to the
// OS and faulting in again on the next step.
#pragma once

namespace wrft {

// Call once at start-up, before the first big allocation. Measured by a reviewer: a batch-8
// training step 181 -> 126 ms.
void KeepFreedMemoryInProcess();

}  // namespace wrft
