// Plans that stop short of a standing lead (plan_lead_stop.h).
#include "harness/eval/plan_lead_stop.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace wrft::harness {

Trajectory StopShortOfStandingLead(const Trajectory& plan_ego, double probability, double gap_m,
                                   double speed_mps, const LeadStopOptions& options) {
  if (!plan_ego.Validate().empty()) return plan_ego;
  if (!(probability >= options.min_probability) || !(speed_mps < options.standing_below_mps) ||
      !std::isfinite(gap_m)) {
    return plan_ego;
  }
  const double stop_m = std::max(0.0, gap_m - options.front_length_m - options.margin_m);
  // The path: the ego's pose at planning time (origin, heading 0), then the plan's poses.
  std::vector<TrajectoryPoint> vertices{TrajectoryPoint{}};
  for (const TrajectoryPoint& p : plan_ego.points()) vertices.push_back(p);
  std::vector<double> arc_m{0.0};
  for (size_t i = 1; i < vertices.size(); ++i) {
    arc_m.push_back(arc_m.back() + std::hypot(vertices[i].x_m - vertices[i - 1].x_m,
                                              vertices[i].y_m - vertices[i - 1].y_m));
  }
  if (arc_m.back() <= stop_m) return plan_ego;  // already stops short
  // The point at stop_m along the path.
  size_t k = 1;
  while (arc_m[k] < stop_m) ++k;  // stop_m lies on segment k-1 -> k (arc_m[k] >= stop_m)
  const double length = arc_m[k] - arc_m[k - 1];
  const double f = length > 0.0 ? (stop_m - arc_m[k - 1]) / length : 0.0;
  const TrajectoryPoint& a = vertices[k - 1];
  const TrajectoryPoint& b = vertices[k];
  const double dyaw = std::remainder(b.yaw_rad - a.yaw_rad, 2.0 * M_PI);
  std::vector<TrajectoryPoint> points = plan_ego.points();
  for (size_t i = 0; i < points.size(); ++i) {
    if (arc_m[i + 1] <= stop_m) continue;
    points[i].x_m = a.x_m + f * (b.x_m - a.x_m);
    points[i].y_m = a.y_m + f * (b.y_m - a.y_m);
    points[i].yaw_rad = a.yaw_rad + f * dyaw;
  }
  return Trajectory(std::move(points));
}

}  // namespace wrft::harness
