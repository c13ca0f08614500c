// `wrft doctor` checks of the geometry libraries the scorer stands on (FCL, GEOS).
#pragma once

#include <vector>

#include "core/probe.h"

namespace wrft::scoring {

// Two overlapping and two separated FCL boxes must collide / not collide.
ProbeResult ProbeFcl();
// A GEOS polygon must contain a point inside it and not one outside it.
ProbeResult ProbeGeos();
std::vector<ComponentVersion> GeometryVersions();

}  // namespace wrft::scoring
