// Pinhole cameras mounted on the ego. Camera frame follows OpenCV (x right, y down, z forward);
// X_EC (T_ego_camera) is the camera's pose in the ego frame (rear axle, x forward, y left, z up).
// The renderer and the model's trajectory projection both use ProjectEgoPoint, so they agree.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/rigid3.h"

namespace wrft {

struct CameraIntrinsics {
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
};

struct Camera {
  std::string name;
  CameraIntrinsics K;
  Rigid3 X_EC;  // camera pose in ego frame (T_ego_camera)
  int width_px = 0;
  int height_px = 0;
};

struct PixelProjection {
  double u_px = 0.0;     // column (OpenCV: pixel centers at integers)
  double v_px = 0.0;     // row
  double depth_m = 0.0;  // z in the camera frame
  bool in_image = false;
};

// Orientation of an OpenCV camera in the ego frame that looks along ego yaw `yaw_rad` (0 =
// forward, +pi/2 = left), pitched down by `pitch_down_rad`, with no roll; mounted at p_E_camera.
Rigid3 MakeCameraPose(const Vec3& p_E_camera, double yaw_rad, double pitch_down_rad);

// Projects a point in the ego frame into `camera`. nullopt when the point is behind the camera
// (depth <= 1 mm); in_image says whether it falls inside [0, width) x [0, height).
std::optional<PixelProjection> ProjectEgoPoint(const Camera& camera, const Vec3& p_E);

struct CameraRig {
  std::string name;
  std::vector<Camera> cameras;
  // nullptr when no camera has that name.
  const Camera* Find(const std::string& camera_name) const;
};

}  // namespace wrft
