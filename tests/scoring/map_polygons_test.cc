// Polygon unions of the map layer on the shapes OpenStreetMap conversions produce.
#include "scoring/map_polygons.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace wrft::scoring
