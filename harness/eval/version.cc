// wrft's version, from the CMake project version.
#include "harness/eval/version.h"

namespace wrft {
const char* WrftVersion() { return WRFT_VERSION_STRING; }
}  // namespace wrft
