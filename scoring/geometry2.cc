// Robust-enough exact predicates on doubles (orientation signs, no epsilons).
#include "scoring/geometry2.h"

#include <algorithm>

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
}  // namespace

Box2 BoundsOf(const std::vector<Point2>& ring) {
  Box2 b{ring.front().x, ring.front().y, ring.front().x, ring.front().y};
  for (const Point2& p : ring) {
    b.min_x = std::min(b.min_x, p.x);
    b.min_y = std::min(b.min_y, p.y);
    b.max_x = std::max(b.max_x, p.x);
    b.max_y = std::max(b.max_y, p.y);
  }
  return b;
}

bool PointStrictlyInside(const std::vector<Point2>& ring, const Point2& p) {
  bool inside = false;
  const size_t n = ring.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = ring[j];
    const Point2& b = ring[i];
    if (Cross(a, b, p) == 0.0 && OnSegment(a, b, p)) return false;  // on the boundary
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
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

std::array<Point2, 4> BoxCorners(const Pose2& X_W_center, double hl, double hw) {
  return {X_W_center * Point2{hl, hw}, X_W_center * Point2{-hl, hw}, X_W_center * Point2{-hl, -hw},
          X_W_center * Point2{hl, -hw}};
}

}  // namespace wrft::scoring
