#include "core/pose2.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wrft {
namespace {

void ExpectPoseNear(const Pose2& a, const Pose2& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(WrapAngle(a.yaw_rad - b.yaw_rad), 0.0, tol);
}

TEST(WrapAngle, MapsIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), -kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), -kPi);
  EXPECT_NEAR(WrapAngle(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  EXPECT_NEAR(WrapAngle(-5.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = WrapAngle(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2.0 * kPi), 0.0, 1e-9);
  }
}

TEST(Pose2, CompositionWithInverseIsIdentity) {
  const Pose2 X_AB{3.0, -2.0, 0.7};
  ExpectPoseNear(X_AB * X_AB.Inverse(), Pose2{});
  ExpectPoseNear(X_AB.Inverse() * X_AB, Pose2{});
  ExpectPoseNear(X_AB.Inverse().Inverse(), X_AB);
}

TEST(Pose2, CompositionIsAssociativeAndRoundTrips) {
  const Pose2 X_AB{1.0, 2.0, 0.3}, X_BC{-4.0, 0.5, -2.1}, X_CD{0.2, 7.0, 3.0};
  ExpectPoseNear((X_AB * X_BC) * X_CD, X_AB * (X_BC * X_CD), 1e-12);
  const Pose2 X_AC = X_AB * X_BC;
  ExpectPoseNear(X_AB.Inverse() * X_AC, X_BC, 1e-12);
}

TEST(Pose2, WorldToEgoByHand) {
  // Ego at (10, 5) facing north (+y). A point 3 m north and 2 m west of the ego is 3 m ahead and
  // 2 m to the left.
  const Pose2 X_WE{10.0, 5.0, kPi / 2.0};
  const Point2 p_E = WorldToEgo(X_WE, Point2{8.0, 8.0});
  EXPECT_NEAR(p_E.x, 3.0, 1e-12);
  EXPECT_NEAR(p_E.y, 2.0, 1e-12);
  const Point2 p_W = EgoToWorld(X_WE, p_E);
  EXPECT_NEAR(p_W.x, 8.0, 1e-12);
  EXPECT_NEAR(p_W.y, 8.0, 1e-12);
  // An agent facing east, seen from the north-facing ego, faces right (-pi/2).
  const Pose2 X_EA = WorldToEgo(X_WE, Pose2{8.0, 8.0, 0.0});
  EXPECT_NEAR(X_EA.yaw_rad, -kPi / 2.0, 1e-12);
  ExpectPoseNear(EgoToWorld(X_WE, X_EA), Pose2{8.0, 8.0, 0.0});
}

TEST(Pose2, RotateVectorIgnoresTranslation) {
  const Pose2 X_WE{100.0, -50.0, kPi / 2.0};
  const Point2 v_W = X_WE.RotateVector(Point2{10.0, 0.0});
  EXPECT_NEAR(v_W.x, 0.0, 1e-12);
  EXPECT_NEAR(v_W.y, 10.0, 1e-12);
}

}  // namespace
}  // namespace wrft
