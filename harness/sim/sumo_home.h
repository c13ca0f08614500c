// SUMO reads some inputs (type maps, XSD schemas) from $SUMO_HOME. wrft sets it for its own
// process, to the data folder of the SUMO it was built against, so users need not export it.
#pragma once

#include <string>

namespace wrft::harness {

// Sets SUMO_HOME to the build-time SUMO data folder unless the user already set it; returns the
// value in effect.
std::string EnsureSumoHome();

}  // namespace wrft::harness
