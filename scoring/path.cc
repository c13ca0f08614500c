// Path projection and interpolation.
#include "scoring/path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace wrft::scoring {

Path::Path(const std::vector<Point2>& points) : Path(points, {}) {}

Path::Path(const std::vector<Point2>& points, const std::vector<double>& headings_rad) {
  if (!headings_rad.empty() && headings_rad.size() != points.size()) {
    throw std::invalid_argument("Path: " + std::to_string(headings_rad.size()) + " headings for " +
                                std::to_string(points.size()) + " points");
  }
  std::vector<double> given;
  for (size_t i = 0; i < points.size(); ++i) {
    const Point2& p = points[i];
    if (!points_.empty() && std::hypot(p.x - points_.back().x, p.y - points_.back().y) < 1e-6) {
      continue;
    }
    s_.push_back(points_.empty()
                     ? 0.0
                     : s_.back() + std::hypot(p.x - points_.back().x, p.y - points_.back().y));
    points_.push_back(p);
    if (!headings_rad.empty()) given.push_back(headings_rad[i]);
  }
  if (points_.size() < 2) return;
  heading_.resize(points_.size());
  for (size_t i = 0; i < points_.size(); ++i) {
    if (!given.empty()) {
      heading_[i] = given[i];
    } else {
      const size_t a = i + 1 < points_.size() ? i : i - 1;
      heading_[i] = std::atan2(points_[a + 1].y - points_[a].y, points_[a + 1].x - points_[a].x);
    }
    // Unwrapped (numpy's unwrap): no step between neighbours larger than pi.
    if (i > 0) heading_[i] = heading_[i - 1] + WrapAngle(heading_[i] - heading_[i - 1]);
  }
}

Path::Projection Path::ProjectFull(const Point2& p) const {
  Projection best{0.0, 0.0};
  double best_d2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < points_.size(); ++i) {
    const Point2& a = points_[i];
    const Point2& b = points_[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const double u = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
    const double qx = a.x + u * dx, qy = a.y + u * dy;
    const double d2 = (p.x - qx) * (p.x - qx) + (p.y - qy) * (p.y - qy);
    if (d2 < best_d2) {
      best_d2 = d2;
      const double cross = dx * (p.y - a.y) - dy * (p.x - a.x);
      best = {s_[i] + u * std::sqrt(len2), std::copysign(std::sqrt(d2), cross)};
    }
  }
  return best;
}

double Path::Project(const Point2& p) const { return empty() ? 0.0 : ProjectFull(p).s_m; }
double Path::LateralOffset(const Point2& p) const {
  return empty() ? 0.0 : ProjectFull(p).lateral_m;
}

Path::Located Path::Locate(double s_m) const {
  s_m = std::clamp(s_m, 0.0, s_.back());
  size_t i = std::upper_bound(s_.begin(), s_.end(), s_m) - s_.begin();
  i = std::clamp<size_t>(i, 1, points_.size() - 1) - 1;
  return {i, (s_m - s_[i]) / (s_[i + 1] - s_[i])};
}

Pose2 Path::PoseAt(double s_m) const {
  if (empty()) return points_.empty() ? Pose2{} : Pose2{points_[0].x, points_[0].y, 0.0};
  const Located l = Locate(s_m);
  const Point2& a = points_[l.segment];
  const Point2& b = points_[l.segment + 1];
  return Pose2{a.x + l.u * (b.x - a.x), a.y + l.u * (b.y - a.y), std::atan2(b.y - a.y, b.x - a.x)};
}

Pose2 Path::InterpolatedPoseAt(double s_m) const {
  if (empty()) return PoseAt(s_m);
  const Located l = Locate(s_m);
  const Point2& a = points_[l.segment];
  const Point2& b = points_[l.segment + 1];
  const double h0 = heading_[l.segment], h1 = heading_[l.segment + 1];
  return Pose2{a.x + l.u * (b.x - a.x), a.y + l.u * (b.y - a.y), WrapAngle(h0 + l.u * (h1 - h0))};
}

Path Path::Offset(double offset_m) const {
  if (empty()) return *this;
  std::vector<Point2> out;
  out.reserve(points_.size());
  for (size_t i = 0; i < points_.size(); ++i) {
    const double h = heading_[i];
    out.push_back({points_[i].x - std::sin(h) * offset_m, points_[i].y + std::cos(h) * offset_m});
  }
  return Path(out, heading_);
}

}  // namespace wrft::scoring
