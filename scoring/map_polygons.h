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

// Gaps between drivable polygons narrower than twice this are seams, not kerbs (m). Polygons
// built from each lane's own offset centerline leave such gaps: on a curved two-way road the two
// directions' segments miss each other by millimetres along their shared edge, and a car
// straddling the centre line would be off the drivable area there (nuPlan's road blocks share
// their edges exactly).
inline constexpr double kSeamToleranceM = 0.05;

// Grows every road segment's polygon into the seams (gaps narrower than 2 x tolerance_m) between
// it and the other drivable polygons (road segments, intersections, car parks), so the drivable
// layer has none; outer edges stay where they are (to within the tolerance at sharp corners).
// Intersections and car parks are left as they are. Returns the area of the seams, m^2 (the closed
// drivable layer's area less the union's).
double CloseDrivableSeams(Map& map, double tolerance_m = kSeamToleranceM);

// The union of simple polygons, each grown by kMergeToleranceM first: every piece's outer ring,
// largest first (pieces of zero area dropped).
std::vector<std::vector<Point2>> UnionRings(const std::vector<std::vector<Point2>>& rings);

// Signed area (counter-clockwise positive), m^2.
double RingArea(const std::vector<Point2>& ring);

}  // namespace wrft::scoring
