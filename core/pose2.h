// SE(2) poses and points in the plane. Names carry frames Drake-style: X_WE is the pose of the ego
// (E) in the world (W), p_W a point in world coordinates; X_WE * X_EA = X_WA. Units: m, rad.
#pragma once

namespace wrft {

inline constexpr double kPi = 3.14159265358979323846;

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

// Wraps an angle to [-pi, pi).
double WrapAngle(double angle_rad);

struct Pose2 {
  double x = 0.0;        // m
  double y = 0.0;        // m
  double yaw_rad = 0.0;  // counter-clockwise from +x

  // Composition: (X_AB * X_BC) = X_AC.
  Pose2 operator*(const Pose2& X_BC) const;
  // X_AB.Inverse() = X_BA.
  Pose2 Inverse() const;
  // p_A = X_AB * p_B.
  Point2 operator*(const Point2& p_B) const;
  // Rotates a free vector (velocity, displacement) from frame B to frame A.
  Point2 RotateVector(const Point2& v_B) const;
};

// World <-> ego helpers for the common case. X_WE: ego pose in world.
Point2 WorldToEgo(const Pose2& X_WE, const Point2& p_W);
Point2 EgoToWorld(const Pose2& X_WE, const Point2& p_E);
Pose2 WorldToEgo(const Pose2& X_WE, const Pose2& X_WA);
Pose2 EgoToWorld(const Pose2& X_WE, const Pose2& X_EA);

}  // namespace wrft
