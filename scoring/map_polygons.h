// Completes and checks a map's polygons with GEOS: lane polygons from centerline buffered by half
// the width (flat ends, as SUMO draws lanes), road-segment polygons as the union of their lanes.
#pragma once

#include <string>

#include "core/map.h"

namespace wrft::scoring {

// Fills empty lane and road-segment polygons, then checks every polygon has at least 3 points and
// non-zero area. Throws std::invalid_argument naming `source` and the layer/index/id at fault.
// A lane without a polygon whose centerline has fewer than two distinct points (a zero-length
// connector, common in networks converted from OpenStreetMap) is removed with one warning line on
// stderr naming it; links through it are joined to what it linked. A road segment's polygon is
// the union of its lanes merged within kMergeToleranceM (sides that should coincide miss by
// rounding); where the union still has several pieces, each extra piece becomes another road
// segment entry with the same id and lanes. Re-indexes the lanes.
void CompleteMapPolygons(Map& map, const std::string& source);

// Polygons closer than this are merged into one (m).
inline constexpr double kMergeToleranceM = 1e-6;

// The union of simple polygons, each grown by kMergeToleranceM first: every piece's outer ring,
// largest first (pieces of zero area dropped).
std::vector<std::vector<Point2>> UnionRings(const std::vector<std::vector<Point2>>& rings);

// Signed area (counter-clockwise positive), m^2.
double RingArea(const std::vector<Point2>& ring);

}  // namespace wrft::scoring
