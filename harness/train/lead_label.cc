#include "harness/train/lead_label.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace wrft::train {

namespace {
struct Point {
  double x = 0, y = 0;
};
}  // namespace

LeadLabel LeadOf(const Sample& sample) {
  // The polyline from the ego (origin of the ego frame) through the path's valid points.
  std::vector<Point> polyline{{0.0, 0.0}};
  const size_t n = sample.path_mask.size();
  for (size_t i = 0; i < n; ++i) {
    if (!sample.path_mask[i]) break;  // the path is valid up to its first masked point
    polyline.push_back({sample.path[2 * i], sample.path[2 * i + 1]});
  }
  LeadLabel best;
  if (polyline.size() < 2) return best;
  double best_s = kLeadMaxGapM;
  for (const AgentFuture& a : sample.agents) {
    if (a.present.empty() || !a.present[0]) continue;
    const Point c{a.pose[0], a.pose[1]};
    // Arc length of the closest point of the polyline, if within the lateral band.
    double s_along = 0.0, closest = kLeadLateralM, closest_s = -1.0;
    for (size_t k = 0; k + 1 < polyline.size(); ++k) {
      const Point p = polyline[k], q = polyline[k + 1];
      const double dx = q.x - p.x, dy = q.y - p.y, len2 = dx * dx + dy * dy;
      const double len = std::sqrt(len2);
      const double u =
          len2 > 0.0 ? std::clamp(((c.x - p.x) * dx + (c.y - p.y) * dy) / len2, 0.0, 1.0) : 0.0;
      const double ex = p.x + u * dx - c.x, ey = p.y + u * dy - c.y;
      const double d = std::sqrt(ex * ex + ey * ey);
      if (d <= closest) {
        closest = d;
        closest_s = s_along + u * len;
      }
      s_along += len;
    }
    if (closest_s <= 0.0) continue;  // beside or behind the ego, or outside the band
    const double gap = std::max(0.0, closest_s - 0.5 * a.length_m);
    if (gap >= best_s) continue;
    best_s = gap;
    best.present = true;
    best.gap_m = static_cast<float>(gap);
    int k = std::min<int>(kLeadSpeedSteps, static_cast<int>(a.present.size()) - 1);
    while (k > 0 && !a.present[k]) --k;
    best.speed_known = k > 0;
    best.speed_mps = 0.0f;
    if (k > 0) {
      const double vx = (a.pose[3 * k] - a.pose[0]) / (0.1 * k);
      const double vy = (a.pose[3 * k + 1] - a.pose[1]) / (0.1 * k);
      best.speed_mps = static_cast<float>(std::sqrt(vx * vx + vy * vy));
    }
  }
  return best;
}

}  // namespace wrft::train
