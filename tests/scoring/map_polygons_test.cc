// Polygon unions of the map layer on the shapes OpenStreetMap conversions produce.
#include "scoring/map_polygons.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scoring/geometry2.h"

namespace wrft::scoring {
namespace {

double TotalArea(const std::vector<std::vector<Point2>>& rings) {
  double a = 0.0;
  for (const auto& r : rings) a += std::abs(RingArea(r));
  return a;
}

// netconvert writes some junction shapes as self-intersecting rings; a bow tie of two 10 x 10 m
// triangles must keep both (100 m^2), not one lobe or none.
TEST(MapPolygons, SelfIntersectingRingKeepsEveryLobe) {
  const std::vector<Point2> bow_tie = {{0, 0}, {20, 10}, {20, 0}, {0, 10}};
  const std::vector<std::vector<Point2>> merged = UnionRings({bow_tie});
  EXPECT_NEAR(TotalArea(merged), 100.0, 1e-3);  // one piece: the merge tolerance joins the tips
}

// A valid ring beside it is unchanged by the repair (its union with itself is itself).
TEST(MapPolygons, ValidRingsUniteAsBefore) {
  const std::vector<Point2> a = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const std::vector<Point2> b = {{10, 0}, {20, 0}, {20, 10}, {10, 10}};
  const std::vector<std::vector<Point2>> merged = UnionRings({a, b});
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(TotalArea(merged), 200.0, 1e-3);
}

bool InAnySegment(const Map& map, Point2 p) {
  for (const RoadSegment& seg : map.road_segments) {
    if (PointStrictlyInside(seg.polygon.ring, p)) return true;
  }
  return false;
}

// Two directions of a road whose shared edge misses by up to 8 mm (a wedge, as the offset
// centerlines of a curved two-way road leave), and a 0.5 m median beside them: the wedge becomes
// drivable, the median and the outside stay off it.
TEST(MapPolygons, SeamsBetweenRoadSegmentsCloseAndMediansStay) {
  Map map;
  map.road_segments.push_back({"east", {}, {{{0, 0}, {100, 0}, {100, 3.5}, {0, 3.5}}}});
  map.road_segments.push_back({"west", {}, {{{0, 3.5}, {100, 3.508}, {100, 7}, {0, 7}}}});
  map.road_segments.push_back({"beyond", {}, {{{0, 7.5}, {100, 7.5}, {100, 11}, {0, 11}}}});
  const Point2 in_seam{50, 3.502};  // the wedge is 4 mm wide there
  ASSERT_FALSE(InAnySegment(map, in_seam));
  const double seams_m2 = CloseDrivableSeams(map);
  EXPECT_TRUE(InAnySegment(map, in_seam));
  for (double x : {0.5, 25.0, 75.0, 99.5}) {
    SCOPED_TRACE(x);
    EXPECT_TRUE(InAnySegment(map, {x, 3.5 + 0.00004 * x}));  // on the seam's mid line
    EXPECT_FALSE(InAnySegment(map, {x, 7.25}));              // the median
    EXPECT_FALSE(InAnySegment(map, {x, -0.01}));             // 1 cm beyond the outer edge
    EXPECT_FALSE(InAnySegment(map, {x, 11.01}));
  }
  EXPECT_FALSE(InAnySegment(map, {-0.01, 1.0}));
  EXPECT_FALSE(InAnySegment(map, {100.01, 5.0}));
  EXPECT_NEAR(seams_m2, 0.4, 1e-3);  // the wedge: 100 m x 8 mm / 2
  // Nothing to close: the outer edges of one segment alone do not move.
  Map alone;
  alone.road_segments.push_back({"only", {}, {{{0, 0}, {10, 0}, {10, 3}, {0, 3}}}});
  EXPECT_NEAR(CloseDrivableSeams(alone), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(RingArea(alone.road_segments[0].polygon.ring)), 30.0, 1e-9);
}

}  // namespace
}  // namespace wrft::scoring
