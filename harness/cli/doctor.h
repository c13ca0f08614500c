// `wrft doctor` and `wrft version`: prove every real dependency works on this machine, and say
// which versions are in use.
#pragma once

#include <iosfwd>
#include <vector>

#include "core/probe.h"

namespace wrft::harness {

// Runs every probe (sumo, osmesa, libtorch, fcl, geos, opencv) in a fresh temporary folder.
std::vector<ProbeResult> RunDoctorProbes();
// Prints one line per probe ("ok" or "FAIL" and the detail); returns the number of failures.
int PrintDoctorReport(const std::vector<ProbeResult>& results, std::ostream& out);

// wrft, its git revision, and SUMO, LibTorch, OpenCV, FCL, GEOS, Eigen, the GL renderer.
std::vector<ComponentVersion> CollectVersions();

}  // namespace wrft::harness
