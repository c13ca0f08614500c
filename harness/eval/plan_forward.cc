// Plans held to forward motion (plan_forward.h).
#include "harness/eval/plan_forward.h"

#include <cmath>
#include <vector>

namespace wrft::harness {

Trajectory HoldForward(const Trajectory& plan_ego) {
  if (!plan_ego.Validate().empty()) return plan_ego;
  std::vector<TrajectoryPoint> points = plan_ego.points();
  TrajectoryPoint kept;  // the ego's pose at planning time: origin, heading 0
  for (TrajectoryPoint& p : points) {
    const double ahead_m =
        (p.x_m - kept.x_m) * std::cos(kept.yaw_rad) + (p.y_m - kept.y_m) * std::sin(kept.yaw_rad);
    if (ahead_m < 0.0) {
      p.x_m = kept.x_m;
      p.y_m = kept.y_m;
      p.yaw_rad = kept.yaw_rad;
    } else {
      kept = p;
    }
  }
  return Trajectory(std::move(points));
}

}  // namespace wrft::harness
