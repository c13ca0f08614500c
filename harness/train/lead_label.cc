#include "harness/train/lead_label.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "scoring/path.h"

namespace wrft::train {

LeadLabel LeadOf(const Sample& sample) {
  // The path from the ego (origin of the ego frame) through the path's valid points.
  std::vector<Point2> points{{0.0, 0.0}};
  const size_t n = sample.path_mask.size();
  for (size_t i = 0; i < n; ++i) {
    if (!sample.path_mask[i]) break;  // the path is valid up to its first masked point
    points.push_back({sample.path[2 * i], sample.path[2 * i + 1]});
  }
  LeadLabel best;
  const scoring::Path path(points);
  if (path.empty()) return best;
  double best_s = kLeadMaxGapM;
  for (const AgentFuture& a : sample.agents) {
    if (a.present.empty() || !a.present[0]) continue;
    const Point2 c{a.pose[0], a.pose[1]};
    if (std::abs(path.LateralOffset(c)) > kLeadLateralM) continue;  // outside the band
    const double closest_s = path.Project(c);
    if (closest_s <= 0.0) continue;  // beside or behind the ego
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
