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
  std::vector<double> in, out;  // given headings of the kept points
  for (size_t i = 0; i < points.size(); ++i) {
    const Point2& p = points[i];
    if (!points_.empty() && std::hypot(p.x - points_.back().x, p.y - points_.back().y) < 1e-6) {
      if (!headings_rad.empty()) out.back() = headings_rad[i];
      continue;
    }
    s_.push_back(points_.empty()
                     ? 0.0
                     : s_.back() + std::hypot(p.x - points_.back().x, p.y - points_.back().y));
    points_.push_back(p);
    if (!headings_rad.empty()) {
      in.push_back(headings_rad[i]);
      out.push_back(headings_rad[i]);
    }
  }
  if (points_.size() < 2) return;
  heading_in_.resize(points_.size());
  heading_out_.resize(points_.size());
  double previous = 0.0;
  // Unwrapped in order (numpy's unwrap): no step larger than pi from one heading to the next.
  auto unwrap = [&](double h, bool first) {
    return previous = first ? h : previous + WrapAngle(h - previous);
  };
  for (size_t i = 0; i < points_.size(); ++i) {
    if (!in.empty()) {
      heading_in_[i] = unwrap(in[i], i == 0);
      heading_out_[i] = unwrap(out[i], false);
    } else {
      const size_t a = i + 1 < points_.size() ? i : i - 1;
      heading_in_[i] = heading_out_[i] = unwrap(
          std::atan2(points_[a + 1].y - points_[a].y, points_[a + 1].x - points_[a].x), i == 0);
    }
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
  const double h0 = l.u == 0.0 ? heading_in_[l.segment] : heading_out_[l.segment];
  const double h1 = heading_in_[l.segment + 1];
  return Pose2{a.x + l.u * (b.x - a.x), a.y + l.u * (b.y - a.y), WrapAngle(h0 + l.u * (h1 - h0))};
}

Path Path::Offset(double offset_m) const {
  if (empty()) return *this;
  std::vector<Point2> out;
  std::vector<double> headings;
  out.reserve(points_.size());
  auto add = [&](const Point2& p, double h) {
    out.push_back({p.x - std::sin(h) * offset_m, p.y + std::cos(h) * offset_m});
    headings.push_back(h);
  };
  for (size_t i = 0; i < points_.size(); ++i) {
    for (size_t k = 0; k < StateCount(i); ++k) add(points_[i], StateHeading(i, k));
  }
  return Path(out, headings);
}

Path Path::Densified(double spacing_m, double s_from_m, double s_to_m,
                     double tangent_half_window_m) const {
  if (empty() || !(spacing_m > 0.0)) return *this;
  // Within [s_from, s_to] each point (kept or added) heads along the secant through the path's
  // points tangent_half_window_m before and after it (clamped to the path): the tangent of a
  // smooth curve through the polyline, as a densely drawn map's points give it.
  auto secant = [&](double s) {
    const Pose2 a = PoseAt(s - tangent_half_window_m), b = PoseAt(s + tangent_half_window_m);
    return std::atan2(b.y - a.y, b.x - a.x);
  };
  auto inside = [&](double s) { return s >= s_from_m && s <= s_to_m; };
  std::vector<Point2> out;
  std::vector<double> headings;
  for (size_t i = 0; i < points_.size(); ++i) {
    const bool drawn = inside(s_[i]);
    for (size_t k = 0; k < (drawn ? 1 : StateCount(i)); ++k) {
      out.push_back(points_[i]);
      headings.push_back(drawn ? secant(s_[i]) : StateHeading(i, k));
    }
    if (i + 1 == points_.size()) break;
    const double length = s_[i + 1] - s_[i];
    if (s_[i + 1] < s_from_m || s_[i] > s_to_m || length <= spacing_m) continue;
    const Point2& a = points_[i];
    const Point2& b = points_[i + 1];
    const int pieces = static_cast<int>(std::ceil(length / spacing_m));
    for (int k = 1; k < pieces; ++k) {
      const double u = static_cast<double>(k) / pieces;
      out.push_back({a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)});
      headings.push_back(secant(s_[i] + u * length));
    }
  }
  return Path(out, headings);
}

std::vector<Point2> Path::WithoutCollinearPoints(const std::vector<Point2>& line) {
  if (line.size() < 3) return line;
  std::vector<Point2> out{line.front()};
  for (size_t i = 1; i + 1 < line.size(); ++i) {
    const Point2& a = out.back();
    const Point2& p = line[i];
    const Point2& b = line[i + 1];
    const double ux = p.x - a.x, uy = p.y - a.y, vx = b.x - p.x, vy = b.y - p.y;
    const double cross = ux * vy - uy * vx, dot = ux * vx + uy * vy;
    const double scale = std::hypot(ux, uy) * std::hypot(vx, vy);
    if (dot > 0.0 && std::abs(cross) <= 1e-12 * scale) continue;
    out.push_back(p);
  }
  out.push_back(line.back());
  return out;
}

std::vector<Point2> Path::Substring(double s_begin_m, double s_end_m) const {
  if (empty()) return points_;
  s_begin_m = std::clamp(s_begin_m, 0.0, s_.back());
  s_end_m = std::clamp(s_end_m, 0.0, s_.back());
  std::vector<Point2> inside;
  size_t states = 0;
  for (size_t i = 0; i < points_.size(); ++i) {
    if (s_[i] < s_begin_m || s_[i] > s_end_m) continue;
    inside.push_back(points_[i]);
    states += StateCount(i);
  }
  if (states > 1) {
    if (inside.size() == 1) inside.push_back(inside.front());  // one joined point: both states
    return inside;
  }
  // Shapely's substring: the piece between the two arc lengths, its ends interpolated.
  const Pose2 a = PoseAt(s_begin_m), b = PoseAt(std::max(s_begin_m, s_end_m));
  std::vector<Point2> piece{{a.x, a.y}};
  for (size_t i = 0; i < points_.size(); ++i) {
    if (s_[i] > s_begin_m && s_[i] < s_end_m) piece.push_back(points_[i]);
  }
  piece.push_back({b.x, b.y});
  return piece;
}

}  // namespace wrft::scoring
