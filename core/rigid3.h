// Minimal 3D vector and rigid transform for camera geometry, kept free of Eigen so that every
// module can include core/ cheaply. X_AB maps points in B to A: p_A = X_AB * p_B.
#pragma once

#include <array>

namespace wrft {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// Row-major 3x3 matrix.
struct Mat3 {
  std::array<double, 9> m = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double operator()(int r, int c) const { return m[3 * r + c]; }
  double& operator()(int r, int c) { return m[3 * r + c]; }
  Vec3 operator*(const Vec3& v) const;
  Mat3 operator*(const Mat3& b) const;
  Mat3 Transposed() const;
};

struct Rigid3 {
  Mat3 R;  // rotation of B's axes in A
  Vec3 t;  // origin of B in A, m
  Vec3 operator*(const Vec3& p_B) const;
  Rigid3 operator*(const Rigid3& X_BC) const;
  Rigid3 Inverse() const;
};

// Rotations about A's axes, right-handed, radians.
Mat3 RotationX(double angle_rad);
Mat3 RotationY(double angle_rad);
Mat3 RotationZ(double angle_rad);

}  // namespace wrft
