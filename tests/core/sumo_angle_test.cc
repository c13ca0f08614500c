#include "core/sumo_angle.h"

#include <gtest/gtest.h>

#include "core/pose2.h"

namespace wrft {
namespace {

TEST(SumoAngle, CardinalDirections) {
  EXPECT_NEAR(SumoAngleDegToYawRad(0.0), kPi / 2.0, 1e-12);     // north
  EXPECT_NEAR(SumoAngleDegToYawRad(90.0), 0.0, 1e-12);          // east
  EXPECT_NEAR(SumoAngleDegToYawRad(180.0), -kPi / 2.0, 1e-12);  // south
  EXPECT_NEAR(SumoAngleDegToYawRad(270.0), -kPi, 1e-12);        // west, wrapped to -pi
  EXPECT_NEAR(YawRadToSumoAngleDeg(kPi / 2.0), 0.0, 1e-12);
  EXPECT_NEAR(YawRadToSumoAngleDeg(0.0), 90.0, 1e-12);
  EXPECT_NEAR(YawRadToSumoAngleDeg(-kPi / 2.0), 180.0, 1e-12);
  EXPECT_NEAR(YawRadToSumoAngleDeg(kPi), 270.0, 1e-12);
  EXPECT_NEAR(YawRadToSumoAngleDeg(-kPi), 270.0, 1e-12);
}

TEST(SumoAngle, RoundTripAndRange) {
  for (double deg = 0.0; deg < 360.0; deg += 7.5) {
    const double back = YawRadToSumoAngleDeg(SumoAngleDegToYawRad(deg));
    EXPECT_NEAR(back, deg, 1e-9) << deg;
    EXPECT_GE(back, 0.0);
    EXPECT_LT(back, 360.0);
  }
  EXPECT_NEAR(SumoAngleDegToYawRad(-90.0), SumoAngleDegToYawRad(270.0), 1e-12);
  EXPECT_NEAR(SumoAngleDegToYawRad(450.0), SumoAngleDegToYawRad(90.0), 1e-12);
}

}  // namespace
}  // namespace wrft
