// O(n^2) ear clipping; lane polygons have tens of vertices.
#include "render/triangulate.h"

#include <cmath>

namespace wrft::render {

namespace {
double Cross(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}
bool InTriangle(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  return Cross(a, b, p) > 0.0 && Cross(b, c, p) > 0.0 && Cross(c, a, p) > 0.0;
}
}  // namespace

std::vector<std::array<int, 3>> Triangulate(const std::vector<Point2>& ring) {
  std::vector<std::array<int, 3>> out;
  const int n = static_cast<int>(ring.size());
  if (n < 3) return out;
  double area2 = 0.0;
  for (int i = 0, j = n - 1; i < n; j = i++) area2 += ring[j].x * ring[i].y - ring[i].x * ring[j].y;
  if (std::abs(area2) < 1e-12) return out;
  std::vector<int> idx(n);
  for (int i = 0; i < n; ++i) idx[i] = area2 > 0 ? i : n - 1 - i;  // counter-clockwise order
  int guard = 0;
  while (idx.size() > 3 && guard < 4 * n * n) {
    bool clipped = false;
    const int m = static_cast<int>(idx.size());
    for (int k = 0; k < m; ++k) {
      const int ia = idx[(k + m - 1) % m], ib = idx[k], ic = idx[(k + 1) % m];
      const Point2 &a = ring[ia], &b = ring[ib], &c = ring[ic];
      ++guard;
      if (Cross(a, b, c) <= 0.0) continue;  // reflex or flat
      bool ear = true;
      for (int q : idx) {
        if (q == ia || q == ib || q == ic) continue;
        if (InTriangle(ring[q], a, b, c)) {
          ear = false;
          break;
        }
      }
      if (!ear) continue;
      out.push_back({ia, ib, ic});
      idx.erase(idx.begin() + k);
      clipped = true;
      break;
    }
    if (!clipped) {
      // Not simple (self-touching after buffering): drop a flat vertex and carry on.
      idx.erase(idx.begin());
    }
  }
  if (idx.size() == 3 && Cross(ring[idx[0]], ring[idx[1]], ring[idx[2]]) > 0.0) {
    out.push_back({idx[0], idx[1], idx[2]});
  }
  return out;
}

}  // namespace wrft::render
