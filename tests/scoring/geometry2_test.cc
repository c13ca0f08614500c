// The box distances and containment PDM-Closed's lead search uses (Shapely's `distance` and
// `within` in NAVSIM), on shapes whose answers are known by hand.
#include "scoring/geometry2.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scoring/path.h"

namespace wrft::scoring {
namespace {

TEST(Geometry2, QuadsDistanceIsTheGapBetweenTheBoxesAndZeroWhereTheyTouch) {
  const auto a = BoxCorners({0.0, 0.0, 0.0}, 2.0, 1.0);  // x in [-2, 2], y in [-1, 1]
  EXPECT_DOUBLE_EQ(QuadsDistance(a, BoxCorners({7.0, 0.0, 0.0}, 2.0, 1.0)), 3.0);
  // Corner to corner: from (2, 1) to (5, 5).
  EXPECT_DOUBLE_EQ(QuadsDistance(a, BoxCorners({7.0, 7.0, 0.0}, 2.0, 2.0)), 5.0);
  // A box turned by 45 degrees whose corner points at a's right side: 1 m short of it.
  const double r = std::sqrt(2.0);
  EXPECT_NEAR(QuadsDistance(a, BoxCorners({3.0 + r, 0.0, M_PI / 4}, 1.0, 1.0)), 1.0, 1e-12);
  EXPECT_EQ(QuadsDistance(a, BoxCorners({4.0, 0.0, 0.0}, 2.0, 1.0)), 0.0);  // touching
  EXPECT_EQ(QuadsDistance(a, BoxCorners({1.0, 0.5, 0.3}, 2.0, 1.0)), 0.0);  // overlapping
}

TEST(Geometry2, QuadRingDistanceAndWithin) {
  // An L-shaped polygon: [0, 10] x [0, 2] and [0, 2] x [0, 10].
  const std::vector<Point2> ring{{0, 0}, {10, 0}, {10, 2}, {2, 2}, {2, 10}, {0, 10}};
  const auto in_foot = BoxCorners({6.0, 1.0, 0.0}, 2.0, 0.5);
  const auto in_the_notch = BoxCorners({6.0, 6.0, 0.0}, 1.0, 1.0);  // x in [5, 7], y in [5, 7]
  const auto across_edge = BoxCorners({9.5, 1.0, 0.0}, 1.0, 0.5);
  EXPECT_EQ(QuadRingDistance(in_foot, ring), 0.0);
  EXPECT_DOUBLE_EQ(QuadRingDistance(in_the_notch, ring), 3.0);  // to y = 2 and to x = 2
  EXPECT_EQ(QuadRingDistance(across_edge, ring), 0.0);
  EXPECT_TRUE(QuadWithinRing(in_foot, ring));
  EXPECT_FALSE(QuadWithinRing(in_the_notch, ring));
  EXPECT_FALSE(QuadWithinRing(across_edge, ring));
  // Touching the boundary from inside still counts as within.
  EXPECT_TRUE(QuadWithinRing(BoxCorners({8.0, 1.0, 0.0}, 2.0, 1.0), ring));
}

// NAVSIM's PDMPath: a vertex's heading is its leaving segment's, interpolated along the segment
// (PoseAt keeps the segment's own); its parallel path moves each vertex along its heading's normal.
TEST(Path, InterpolatedHeadingsAndTheParallelPathAreNavsims) {
  const Path l({{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}});  // east, then north
  EXPECT_DOUBLE_EQ(l.PoseAt(5.0).yaw_rad, 0.0);
  EXPECT_NEAR(l.InterpolatedPoseAt(5.0).yaw_rad, M_PI / 4, 1e-12);  // from 0 to pi / 2
  EXPECT_NEAR(l.InterpolatedPoseAt(15.0).yaw_rad, M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(l.InterpolatedPoseAt(15.0).y, 5.0);
  // 1 m to the left: the corner vertex (heading north) moves west, to (9, 0), not along the
  // bisector to (9, 1).
  const Path left = l.Offset(1.0);
  ASSERT_EQ(left.points().size(), 3u);
  EXPECT_NEAR(left.points()[0].y, 1.0, 1e-12);
  EXPECT_NEAR(left.points()[1].x, 9.0, 1e-12);
  EXPECT_NEAR(left.points()[1].y, 0.0, 1e-12);
  EXPECT_NEAR(left.points()[2].x, 9.0, 1e-12);
  // It keeps the centreline's headings: east at its start, although its first segment points
  // south-east.
  EXPECT_NEAR(left.InterpolatedPoseAt(0.0).yaw_rad, 0.0, 1e-12);
  // Headings are unwrapped: a turn across +-pi interpolates the short way round.
  const Path west({{0.0, 0.0}, {-10.0, 0.01}, {-20.0, -0.01}});
  EXPECT_NEAR(std::abs(west.InterpolatedPoseAt(15.0).yaw_rad), M_PI, 1e-2);
}

}  // namespace
}  // namespace wrft::scoring
