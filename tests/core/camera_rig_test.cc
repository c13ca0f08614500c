#include "core/camera_rig.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/pose2.h"

namespace wrft {
namespace {

Camera FrontCamera(double height_m, double pitch_down_rad) {
  Camera c;
  c.name = "front";
  c.K = {1000.0, 1000.0, 960.0, 540.0};
  c.width_px = 1920;
  c.height_px = 1080;
  c.X_EC = MakeCameraPose(Vec3{1.5, 0.0, height_m}, 0.0, pitch_down_rad);
  return c;
}

TEST(CameraRig, GroundPointTenMetresAheadByHand) {
  // Camera 1.5 m above ground above the point x = 1.5; the ground point 10 m ahead of the camera
  // is straight ahead (u = cx) and 1.5 m below the optical axis: v = cy + f * 1.5 / 10 = 690.
  const Camera cam = FrontCamera(1.5, 0.0);
  const auto proj = ProjectEgoPoint(cam, Vec3{11.5, 0.0, 0.0});
  ASSERT_TRUE(proj.has_value());
  EXPECT_NEAR(proj->u_px, 960.0, 1e-9);
  EXPECT_NEAR(proj->v_px, 690.0, 1e-9);
  EXPECT_NEAR(proj->depth_m, 10.0, 1e-9);
  EXPECT_TRUE(proj->in_image);
}

TEST(CameraRig, LeftOfEgoProjectsLeftInImage) {
  const Camera cam = FrontCamera(1.5, 0.0);
  // 2 m to the left (ego +y) at 10 m: u = cx - f * 2 / 10 = 760.
  const auto proj = ProjectEgoPoint(cam, Vec3{11.5, 2.0, 1.5});
  ASSERT_TRUE(proj.has_value());
  EXPECT_NEAR(proj->u_px, 760.0, 1e-9);
  EXPECT_NEAR(proj->v_px, 540.0, 1e-9);
}

TEST(CameraRig, PitchedCameraSeesGroundPointOnAxis) {
  // Pitched down by atan(1.5 / 10), the ground point 10 m ahead lies on the optical axis.
  const Camera cam = FrontCamera(1.5, std::atan2(1.5, 10.0));
  const auto proj = ProjectEgoPoint(cam, Vec3{11.5, 0.0, 0.0});
  ASSERT_TRUE(proj.has_value());
  EXPECT_NEAR(proj->u_px, 960.0, 1e-9);
  EXPECT_NEAR(proj->v_px, 540.0, 1e-9);
  EXPECT_NEAR(proj->depth_m, std::hypot(10.0, 1.5), 1e-9);
}

TEST(CameraRig, BehindCameraIsRejectedAndSideCameraSeesIt) {
  const Camera front = FrontCamera(1.5, 0.0);
  EXPECT_FALSE(ProjectEgoPoint(front, Vec3{-5.0, 0.0, 1.5}).has_value());
  Camera left = front;
  left.X_EC = MakeCameraPose(Vec3{1.5, 0.0, 1.5}, kPi / 2.0, 0.0);
  const auto proj = ProjectEgoPoint(left, Vec3{1.5, 10.0, 1.5});
  ASSERT_TRUE(proj.has_value());
  EXPECT_NEAR(proj->u_px, 960.0, 1e-9);
  EXPECT_NEAR(proj->depth_m, 10.0, 1e-9);
}

TEST(CameraRig, FindByName) {
  CameraRig rig{"test", {FrontCamera(1.5, 0.0)}};
  EXPECT_NE(rig.Find("front"), nullptr);
  EXPECT_EQ(rig.Find("rear"), nullptr);
}

}  // namespace
}  // namespace wrft
