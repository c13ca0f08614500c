// Mat3 / Rigid3 arithmetic.
#include "core/rigid3.h"

#include <cmath>

namespace wrft {

Vec3 Mat3::operator*(const Vec3& v) const {
  return Vec3{m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
              m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

Mat3 Mat3::operator*(const Mat3& b) const {
  Mat3 out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out(r, c) = (*this)(r, 0) * b(0, c) + (*this)(r, 1) * b(1, c) + (*this)(r, 2) * b(2, c);
    }
  }
  return out;
}

Mat3 Mat3::Transposed() const {
  Mat3 out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out(r, c) = (*this)(c, r);
  }
  return out;
}

Vec3 Rigid3::operator*(const Vec3& p_B) const {
  const Vec3 r = R * p_B;
  return Vec3{r.x + t.x, r.y + t.y, r.z + t.z};
}

Rigid3 Rigid3::operator*(const Rigid3& X_BC) const { return Rigid3{R * X_BC.R, (*this) * X_BC.t}; }

Rigid3 Rigid3::Inverse() const {
  const Mat3 Rt = R.Transposed();
  const Vec3 mt = Rt * t;
  return Rigid3{Rt, Vec3{-mt.x, -mt.y, -mt.z}};
}

Mat3 RotationX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return Mat3{{1, 0, 0, 0, c, -s, 0, s, c}};
}
Mat3 RotationY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return Mat3{{c, 0, s, 0, 1, 0, -s, 0, c}};
}
Mat3 RotationZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return Mat3{{c, -s, 0, s, c, 0, 0, 0, 1}};
}

}  // namespace wrft
