#include "core/agent_box.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace wrft {
namespace {

TEST(AgentBox, CornersOfRotatedBox) {
  AgentBox box;
  box.X_W_center = Pose2{10.0, 0.0, kPi / 2.0};
  box.length_m = 4.0;
  box.width_m = 2.0;
  const auto c = box.CornersWorld();
  // Facing north: front-left corner is 2 m north, 1 m west of the center.
  EXPECT_NEAR(c[0].x, 9.0, 1e-12);
  EXPECT_NEAR(c[0].y, 2.0, 1e-12);
  EXPECT_NEAR(c[2].x, 11.0, 1e-12);
  EXPECT_NEAR(c[2].y, -2.0, 1e-12);
}

TEST(AgentBox, ClassNames) {
  EXPECT_EQ(AgentClassFromString("bus"), AgentClass::kBus);
  EXPECT_STREQ(AgentClassName(AgentClass::kPedestrian), "pedestrian");
  try {
    AgentClassFromString("tram");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'tram'"));
  }
}

}  // namespace
}  // namespace wrft
