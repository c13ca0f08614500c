#include "harness/train/progress_reward.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "scoring/path.h"

namespace wrft::train {
namespace {

// The mean plan's path from the origin, extended straight past its last point by its own length
// (at least 50 m) along its last segment; empty when the plan stands.
scoring::Path ExtendedMeanPath(const float* mean_xy, int T) {
  std::vector<Point2> points{{0.0, 0.0}};
  for (int j = 0; j < T; ++j) points.push_back({mean_xy[2 * j], mean_xy[2 * j + 1]});
  const scoring::Path path(points);
  if (path.empty()) return path;
  const std::vector<Point2>& p = path.points();
  const Point2 last = p.back(), before = p[p.size() - 2];
  const double dx = last.x - before.x, dy = last.y - before.y;
  const double segment = std::hypot(dx, dy);
  const double extend = std::max(path.LengthM(), 50.0);
  std::vector<Point2> extended = p;
  extended.push_back({last.x + dx / segment * extend, last.y + dy / segment * extend});
  return scoring::Path(extended);
}

}  // namespace

void AddProgressRewards(const float* samples_xy, const float* mean_xy, int G, int T, double weight,
                        float* rewards, double threshold_m) {
  if (G <= 0 || T <= 0) return;
  const scoring::Path path = ExtendedMeanPath(mean_xy, T);
  std::vector<double> progress(G, 0.0);
  std::vector<bool> failed(G, false);
  double best = 0.0;
  for (int g = 0; g < G; ++g) {
    const float* r = rewards + static_cast<size_t>(g) * T;
    failed[g] = std::any_of(r, r + T, [](float v) { return v < 0.0f; });
    const float* last = samples_xy + (static_cast<size_t>(g) * T + T - 1) * 2;
    progress[g] = path.empty() ? 0.0 : path.Project({last[0], last[1]});
    if (!failed[g]) best = std::max(best, progress[g]);
  }
  for (int g = 0; g < G; ++g) {
    const double ep = failed[g] ? 0.0 : best < threshold_m ? 1.0 : progress[g] / best;
    rewards[static_cast<size_t>(g) * T + T - 1] += static_cast<float>(weight * ep);
  }
}

}  // namespace wrft::train
