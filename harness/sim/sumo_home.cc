// SUMO_HOME default for this process.
#include "harness/sim/sumo_home.h"

#include <cstdlib>

namespace wrft::harness {

std::string EnsureSumoHome() {
  setenv("SUMO_HOME", WRFT_SUMO_HOME, /*overwrite=*/0);
  const char* home = std::getenv("SUMO_HOME");
  return home ? home : "";
}

}  // namespace wrft::harness
