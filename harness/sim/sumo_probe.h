// `wrft doctor` checks of embedded SUMO (libsumo) and of a sumo process over TraCI (libtraci, what
// --sumo-gui uses), and SUMO's version string.
#pragma once

#include <string>

#include "core/probe.h"

namespace wrft::harness {

// Writes a 200 m one-lane network into `work_dir`, loads it in libsumo, inserts a vehicle,
// steps 3 s at 0.1 s and checks the vehicle moved. Closes the simulation before returning.
ProbeResult ProbeSumo(const std::string& work_dir);
// The same through libtraci against a `sumo` process it starts.
ProbeResult ProbeSumoOverTraci(const std::string& work_dir);
std::string SumoVersion();

}  // namespace wrft::harness
