// SE(2) composition, inversion and the world <-> ego helpers.
#include "core/pose2.h"

#include <cmath>

namespace wrft {

double WrapAngle(double angle_rad) {
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  double wrapped = a - kPi;
  // fmod may round up to exactly +pi; the range is half-open.
  return wrapped >= kPi ? wrapped - 2.0 * kPi : wrapped;
}

Pose2 Pose2::operator*(const Pose2& X_BC) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return Pose2{x + c * X_BC.x - s * X_BC.y, y + s * X_BC.x + c * X_BC.y,
               WrapAngle(yaw_rad + X_BC.yaw_rad)};
}

Pose2 Pose2::Inverse() const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return Pose2{-c * x - s * y, s * x - c * y, WrapAngle(-yaw_rad)};
}

Point2 Pose2::operator*(const Point2& p_B) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return Point2{x + c * p_B.x - s * p_B.y, y + s * p_B.x + c * p_B.y};
}

Point2 Pose2::RotateVector(const Point2& v_B) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return Point2{c * v_B.x - s * v_B.y, s * v_B.x + c * v_B.y};
}

Point2 WorldToEgo(const Pose2& X_WE, const Point2& p_W) { return X_WE.Inverse() * p_W; }
Point2 EgoToWorld(const Pose2& X_WE, const Point2& p_E) { return X_WE * p_E; }
Pose2 WorldToEgo(const Pose2& X_WE, const Pose2& X_WA) { return X_WE.Inverse() * X_WA; }
Pose2 EgoToWorld(const Pose2& X_WE, const Pose2& X_EA) { return X_WE * X_EA; }

}  // namespace wrft
