// Camera mounting and pinhole projection.
#include "core/camera_rig.h"

namespace wrft {

Rigid3 MakeCameraPose(const Vec3& p_E_camera, double yaw_rad, double pitch_down_rad) {
  // Columns are the camera axes in the ego frame for a forward camera: x_C = -y_E (right),
  // y_C = -z_E (down), z_C = x_E (forward).
  const Mat3 R_E_C_forward{{0, 0, 1, -1, 0, 0, 0, -1, 0}};
  // A positive rotation about ego +y tilts +x towards -z (down); yaw is applied last.
  const Mat3 R = RotationZ(yaw_rad) * RotationY(pitch_down_rad) * R_E_C_forward;
  return Rigid3{R, p_E_camera};
}

std::optional<PixelProjection> ProjectEgoPoint(const Camera& camera, const Vec3& p_E) {
  const Vec3 p_C = camera.X_EC.Inverse() * p_E;
  if (p_C.z <= 1e-3) return std::nullopt;
  PixelProjection out;
  out.u_px = camera.K.fx_px * p_C.x / p_C.z + camera.K.cx_px;
  out.v_px = camera.K.fy_px * p_C.y / p_C.z + camera.K.cy_px;
  out.depth_m = p_C.z;
  out.in_image = out.u_px >= 0.0 && out.u_px < camera.width_px && out.v_px >= 0.0 &&
                 out.v_px < camera.height_px;
  return out;
}

const Camera* CameraRig::Find(const std::string& camera_name) const {
  for (const Camera& c : cameras) {
    if (c.name == camera_name) return &c;
  }
  return nullptr;
}

}  // namespace wrft
