// wrft's version, from the CMake project version.
#include "harness/version.h"

namespace wrft {
const char* WrftVersion() { return WRFT_VERSION_STRING; }
}  // namespace wrft
