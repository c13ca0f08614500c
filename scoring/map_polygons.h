// Completes and checks a map's polygons with GEOS: lane polygons from centerline buffered by half
// the width (flat ends, as SUMO draws lanes), road-segment polygons as the union of their lanes.
#pragma once

#include <string>

#include "core/map.h"

namespace wrft::scoring {

// Fills empty lane and road-segment polygons, then checks every polygon has at least 3 points and
// non-zero area. Throws std::invalid_argument naming `source` and the layer/index/id at fault.
// Re-indexes the lanes.
void CompleteMapPolygons(Map& map, const std::string& source);

// Signed area (counter-clockwise positive), m^2.
double RingArea(const std::vector<Point2>& ring);

}  // namespace wrft::scoring
