#include "core/heap_tuning.h"

#include <malloc.h>

namespace wrft {

void KeepFreedMemoryInProcess() {
  mallopt(M_MMAP_THRESHOLD, 512 << 20);  // blocks up to 512 MiB come from the heap, not mmap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);    // the heap's top is returned only beyond 1 GiB free
}

}  // namespace wrft
