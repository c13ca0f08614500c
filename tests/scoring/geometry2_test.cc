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

// Two lanes' discrete paths joined at a repeated point with a kink: NAVSIM's PDMPath keeps both
// states, so the second lane's first segment turns from its own heading, the point itself has the
// arriving one, the parallel path gets two points there, and the substring counts it twice.
TEST(Path, AJoinedPointKeepsBothLanesHeadings) {
  const double kink = 0.2;  // rad, the second lane's heading
  const Point2 join{10.0, 0.0};
  const Point2 end{10.0 + 10.0 * std::cos(kink), 10.0 * std::sin(kink)};
  const Path p({{0.0, 0.0}, join, join, end}, {0.0, 0.0, kink, kink});
  ASSERT_EQ(p.points().size(), 3u);
  EXPECT_NEAR(p.InterpolatedPoseAt(15.0).yaw_rad, kink, 1e-12);  // not halfway from 0
  EXPECT_NEAR(p.InterpolatedPoseAt(10.0).yaw_rad, 0.0, 1e-12);   // the arriving heading
  const Path left = p.Offset(1.0);
  ASSERT_EQ(left.points().size(), 4u);
  EXPECT_NEAR(left.points()[1].x, 10.0, 1e-12);
  EXPECT_NEAR(left.points()[2].x, 10.0 - std::sin(kink), 1e-12);
  // Only the joined point lies in [9, 11]: as NAVSIM's two states it is a corridor of its own.
  EXPECT_EQ(p.Substring(9.0, 11.0).size(), 2u);
  // No state in [2, 8]: the exact piece between the two arc lengths.
  const std::vector<Point2> piece = p.Substring(2.0, 8.0);
  ASSERT_EQ(piece.size(), 2u);
  EXPECT_DOUBLE_EQ(piece[0].x, 2.0);
  EXPECT_DOUBLE_EQ(piece[1].x, 8.0);
}

// Densified keeps the polyline and its arc lengths, adds points, and heads them along the secant
// over 1 m either side (a smooth curve's tangent: the corner is rounded over 2 m, not stepped);
// WithoutCollinearPoints gives the original corners back.
TEST(Path, DensifiedKeepsTheLineAndSmoothsItsHeadings) {
  const Path l({{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}});
  const Path d = l.Densified(0.25, 0.0, 100.0, 1.0);
  EXPECT_EQ(d.points().size(), 81u);  // 40 pieces on each segment
  EXPECT_DOUBLE_EQ(d.LengthM(), 20.0);
  EXPECT_NEAR(d.PoseAt(7.3).x, 7.3, 1e-12);
  EXPECT_NEAR(d.InterpolatedPoseAt(5.0).yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(d.InterpolatedPoseAt(8.5).yaw_rad, 0.0, 1e-12);  // the secant still on the chord
  EXPECT_NEAR(d.InterpolatedPoseAt(9.5).yaw_rad, std::atan2(0.5, 1.5), 1e-12);
  EXPECT_NEAR(d.InterpolatedPoseAt(10.0).yaw_rad, M_PI / 4, 1e-12);
  EXPECT_NEAR(d.InterpolatedPoseAt(15.0).yaw_rad, M_PI / 2, 1e-12);
  const std::vector<Point2> corners = Path::WithoutCollinearPoints(d.points());
  ASSERT_EQ(corners.size(), 3u);
  EXPECT_DOUBLE_EQ(corners[1].x, 10.0);
  EXPECT_DOUBLE_EQ(corners[1].y, 0.0);
  // Only where asked: the second segment stays as it was.
  EXPECT_EQ(l.Densified(0.25, 0.0, 5.0, 1.0).points().size(), 42u);
}

}  // namespace
}  // namespace wrft::scoring
