// The human's curve speed on hand-built paths: a straight road caps nothing, a circle of radius R
// caps at sqrt(a R), and the cap before a curve allows braking to it at the chosen deceleration.
#include "harness/sim/curve_speed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace wrft::harness {
namespace {

// 50 m straight along +x, then a right-hand quarter circle of radius_m, then 50 m straight.
scoring::Path StraightArcStraight(double radius_m) {
  std::vector<Point2> p;
  for (double x = 0.0; x < 50.0; x += 1.0) p.push_back({x, 0.0});
  const int n = 90;
  for (int i = 0; i <= n; ++i) {
    const double a = 0.5 * M_PI * i / n;  // turned so far
    p.push_back({50.0 + radius_m * std::sin(a), -radius_m * (1.0 - std::cos(a))});
  }
  for (double d = 1.0; d <= 50.0; d += 1.0) p.push_back({50.0 + radius_m, -radius_m - d});
  return scoring::Path(p);
}

TEST(CurveSpeed, CurvatureOfACircleIsOneOverItsRadius) {
  const scoring::Path path = StraightArcStraight(8.0);
  const double arc_middle_m = 50.0 + 0.25 * M_PI * 8.0;
  EXPECT_NEAR(PathCurvaturePerM(path, arc_middle_m, 2.5), 1.0 / 8.0, 0.005);
  EXPECT_NEAR(PathCurvaturePerM(path, 20.0, 2.5), 0.0, 1e-9);
}

TEST(CurveSpeed, StraightRoadCapsNothing) {
  const scoring::Path straight({{0.0, 0.0}, {200.0, 0.0}});
  EXPECT_EQ(CurveSpeedCapMps(straight, 10.0), std::numeric_limits<double>::infinity());
}

TEST(CurveSpeed, CapInTheCurveAndBrakingDistanceBeforeIt) {
  const double radius_m = 8.0;
  const scoring::Path path = StraightArcStraight(radius_m);
  CurveSpeedParams p;
  p.lateral_accel_mps2 = 3.0;
  p.decel_mps2 = 1.5;
  const double in_curve = std::sqrt(p.lateral_accel_mps2 * radius_m);  // 4.9 m/s
  EXPECT_NEAR(CurveSpeedCapMps(path, 50.0 + 0.25 * M_PI * radius_m, p), in_curve, 0.15);
  // 20 m before the arc: braking to the arc's full curvature, which the +-2.5 m window sees from
  // 2.5 m into the arc on.
  const double before = std::sqrt(in_curve * in_curve + 2.0 * p.decel_mps2 * (20.0 + 2.5));
  EXPECT_NEAR(CurveSpeedCapMps(path, 30.0, p), before, 0.15);
  EXPECT_GT(CurveSpeedCapMps(path, 30.0, p), CurveSpeedCapMps(path, 45.0, p));
  // Beyond the lookahead nothing is seen; past the curve nothing is left.
  p.lookahead_m = 10.0;
  EXPECT_EQ(CurveSpeedCapMps(path, 20.0, p), std::numeric_limits<double>::infinity());
  EXPECT_EQ(CurveSpeedCapMps(path, 50.0 + 0.5 * M_PI * radius_m + 5.0, p),
            std::numeric_limits<double>::infinity());
}

TEST(CurveSpeed, TightCornerStillDrivenAtTheFloor) {
  const scoring::Path path = StraightArcStraight(0.5);  // 3.1 m/s over the 5 m window
  CurveSpeedParams p;
  p.min_speed_mps = 4.0;
  EXPECT_DOUBLE_EQ(CurveSpeedCapMps(path, 50.0, p), 4.0);
}

}  // namespace
}  // namespace wrft::harness
