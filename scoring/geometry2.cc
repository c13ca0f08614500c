// Robust-enough exact predicates on doubles (orientation signs, no epsilons).
#include "scoring/geometry2.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wrft::scoring {

namespace {
double Cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
int Sign(double v) { return (v > 0.0) - (v < 0.0); }
bool OnSegment(const Point2& a, const Point2& b, const Point2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
double SegmentsDistance(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  if (SegmentsIntersect(a, b, c, d)) return 0.0;
  return std::min({PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d),
                   PointSegmentDistance(c, a, b), PointSegmentDistance(d, a, b)});
}
}  // namespace

double PointSegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double u =
      len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + u * dx), p.y - (a.y + u * dy));
}
bool SegmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int d1 = Sign(Cross(c, d, a)), d2 = Sign(Cross(c, d, b));
  const int d3 = Sign(Cross(a, b, c)), d4 = Sign(Cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && OnSegment(c, d, a)) || (d2 == 0 && OnSegment(c, d, b)) ||
         (d3 == 0 && OnSegment(a, b, c)) || (d4 == 0 && OnSegment(a, b, d));
}

bool SegmentIntersectsQuad(const Point2& a, const Point2& b, const std::array<Point2, 4>& quad) {
  for (int i = 0; i < 4; ++i) {
    if (SegmentsIntersect(a, b, quad[i], quad[(i + 1) % 4])) return true;
  }
  // No edge crossing: the segment is either wholly inside or wholly outside.
  const std::vector<Point2> ring(quad.begin(), quad.end());
  return PointStrictlyInside(ring, a);
}

double BearingDeg(const Pose2& from, const Point2& to) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  if (dx == 0.0 && dy == 0.0) return 0.0;
  return std::abs(WrapAngle(std::atan2(dy, dx) - from.yaw_rad)) * 180.0 / kPi;
}

bool QuadTouchesRing(const std::array<Point2, 4>& quad, const std::vector<Point2>& ring) {
  if (ring.size() < 3) return false;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    if (SegmentIntersectsQuad(ring[j], ring[i], quad)) return true;
  }
  // No edge of the ring touches the quad: the quad is wholly inside the ring or outside it.
  return PointStrictlyInside(ring, quad[0]);
}

bool QuadsOverlap(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b) {
  for (const auto* poly : {&a, &b}) {
    for (int i = 0; i < 4; ++i) {
      const Point2& p = (*poly)[i];
      const Point2& q = (*poly)[(i + 1) % 4];
      const double nx = -(q.y - p.y), ny = q.x - p.x;  // an edge normal
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const Point2& c : a)
        amin = std::min(amin, nx * c.x + ny * c.y), amax = std::max(amax, nx * c.x + ny * c.y);
      for (const Point2& c : b)
        bmin = std::min(bmin, nx * c.x + ny * c.y), bmax = std::max(bmax, nx * c.x + ny * c.y);
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

double QuadsDistance(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b) {
  if (QuadsOverlap(a, b)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      d = std::min(d, SegmentsDistance(a[i], a[(i + 1) % 4], b[j], b[(j + 1) % 4]));
    }
  }
  return d;
}

double QuadRingDistance(const std::array<Point2, 4>& quad, const std::vector<Point2>& ring) {
  if (ring.empty()) return std::numeric_limits<double>::infinity();
  if (QuadTouchesRing(quad, ring)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    for (int k = 0; k < 4; ++k) {
      d = std::min(d, SegmentsDistance(ring[j], ring[i], quad[k], quad[(k + 1) % 4]));
    }
  }
  return d;
}

bool QuadWithinRing(const std::array<Point2, 4>& quad, const std::vector<Point2>& ring) {
  if (ring.size() < 3) return false;
  // A corner strictly outside, or a ring vertex strictly inside the quad, breaks containment.
  const std::vector<Point2> q(quad.begin(), quad.end());
  for (const Point2& c : quad) {
    if (PointStrictlyInside(ring, c)) continue;
    bool on_boundary = false;
    for (size_t i = 0, j = ring.size() - 1; i < ring.size() && !on_boundary; j = i++) {
      on_boundary = PointSegmentDistance(c, ring[j], ring[i]) == 0.0;
    }
    if (!on_boundary) return false;
  }
  for (const Point2& v : ring) {
    if (PointStrictlyInside(q, v)) return false;
  }
  return true;
}

std::array<Point2, 4> BoxCorners(const Pose2& X_W_center, double hl, double hw) {
  return {X_W_center * Point2{hl, hw}, X_W_center * Point2{-hl, hw}, X_W_center * Point2{-hl, -hw},
          X_W_center * Point2{hl, -hw}};
}

std::array<Point2, 4> EgoCorners(const Pose2& X_W_rear_axle, const VehicleParams& vehicle) {
  return BoxCorners(X_W_rear_axle * Pose2{vehicle.RearAxleToCenterM(), 0.0, 0.0},
                    vehicle.HalfLengthM(), vehicle.HalfWidthM());
}

}  // namespace wrft::scoring
