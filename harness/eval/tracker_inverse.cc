// Fixed-point pre-shaping of a plan for the LQR tracker.
#include "harness/eval/tracker_inverse.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/pose2.h"
#include "scoring/trajectory_sim.h"

namespace wrft::harness {
namespace {

constexpr double kDtS = 0.1;

// Per plan point, the index of the simulated state at its time, or -1 when off the grid.
std::vector<int> StateIndices(const Trajectory& plan, int num_states) {
  std::vector<int> k;
  for (const TrajectoryPoint& p : plan.points()) {
    const double steps = p.t_s / kDtS;
    const int i = static_cast<int>(std::lround(steps));
    if (std::abs(steps - i) > 1e-6 || i < 1 || i >= num_states) return {};
    k.push_back(i);
  }
  return k;
}

// The tracked states' poses at the plan's times, in the ego frame.
std::vector<Pose2> TrackedPosesEgo(const EgoState& ego, const Trajectory& plan,
                                   const std::vector<int>& k, int num_states,
                                   const scoring::VehicleParams& vehicle,
                                   const scoring::LqrParams& lqr) {
  const std::vector<scoring::SimState> s =
      scoring::SimulatePlan(ego, plan, num_states, kDtS, vehicle, lqr);
  std::vector<Pose2> out;
  for (int i : k) {
    out.push_back(
        WorldToEgo(ego.X_W_rear_axle, Pose2{s[i].x_m, s[i].y_m, s[i].heading_rad}));
  }
  return out;
}

double LargestMiss(const Trajectory& target, const std::vector<Pose2>& tracked) {
  double worst = 0.0;
  for (size_t j = 0; j < tracked.size(); ++j) {
    worst = std::max(worst, std::hypot(tracked[j].x - target[j].x_m, tracked[j].y - target[j].y_m));
  }
  return worst;
}

}  // namespace

TrackerInverseResult InvertTracker(const EgoState& ego, const Trajectory& plan_ego,
                                   const scoring::VehicleParams& vehicle,
                                   const scoring::LqrParams& lqr,
                                   const TrackerInverseOptions& options) {
  TrackerInverseResult r{plan_ego, 0.0, 0.0};
  if (!plan_ego.Validate(2).empty()) return r;
  const int num_states = 41;
  const std::vector<int> k = StateIndices(plan_ego, num_states);
  if (k.empty()) return r;
  std::vector<Pose2> tracked = TrackedPosesEgo(ego, plan_ego, k, num_states, vehicle, lqr);
  r.max_miss_before_m = r.max_miss_after_m = LargestMiss(plan_ego, tracked);
  std::vector<TrajectoryPoint> current = plan_ego.points();
  // How far each pose may move: a share of the plan's arc length up to it (a standing or
  // creeping plan, which the tracker cannot steer anywhere, is hardly moved).
  std::vector<double> shift_cap_m, turn_cap_rad;
  double arc_m = 0.0, px = 0.0, py = 0.0;
  for (const TrajectoryPoint& q : plan_ego.points()) {
    arc_m += std::hypot(q.x_m - px, q.y_m - py);
    px = q.x_m;
    py = q.y_m;
    shift_cap_m.push_back(std::min(options.max_shift_m, options.shift_per_arc * arc_m));
    turn_cap_rad.push_back(options.max_turn_rad * std::min(1.0, arc_m / options.full_turn_arc_m));
  }
  for (int it = 0; it < options.iterations; ++it) {
    for (size_t j = 0; j < current.size(); ++j) {
      const TrajectoryPoint& want = plan_ego[j];
      double ex = want.x_m - tracked[j].x, ey = want.y_m - tracked[j].y;
      if (options.lateral_only || options.along_only_when_ahead) {
        const double nx = -std::sin(want.yaw_rad), ny = std::cos(want.yaw_rad);
        const double across = ex * nx + ey * ny;
        double along = ex * ny - ey * nx;  // along the heading (cos, sin) = (ny, -nx)
        if (options.lateral_only) along = 0.0;
        if (options.along_only_when_ahead) along = std::min(along, 0.0);
        ex = across * nx + along * ny;
        ey = across * ny - along * nx;
      }
      double dx = current[j].x_m + ex - want.x_m;
      double dy = current[j].y_m + ey - want.y_m;
      const double d = std::hypot(dx, dy);
      if (d > shift_cap_m[j]) {
        dx *= shift_cap_m[j] / d;
        dy *= shift_cap_m[j] / d;
      }
      const double turn = options.correct_heading ? WrapAngle(want.yaw_rad - tracked[j].yaw_rad) : 0.0;
      const double dyaw = std::clamp(WrapAngle(current[j].yaw_rad + turn - want.yaw_rad),
                                     -turn_cap_rad[j], turn_cap_rad[j]);
      current[j].x_m = want.x_m + dx;
      current[j].y_m = want.y_m + dy;
      current[j].yaw_rad = WrapAngle(want.yaw_rad + dyaw);
    }
    if (options.monotonic) {
      // Never behind the point before along the original plan's step there: a plan that goes
      // forward is not turned into one that reverses.
      double px = 0.0, py = 0.0, wx = 0.0, wy = 0.0;
      for (size_t j = 0; j < current.size(); ++j) {
        double ux = plan_ego[j].x_m - wx, uy = plan_ego[j].y_m - wy;
        const double len = std::hypot(ux, uy);
        wx = plan_ego[j].x_m;
        wy = plan_ego[j].y_m;
        if (len > 1e-6) {
          ux /= len;
          uy /= len;
          const double d = (current[j].x_m - px) * ux + (current[j].y_m - py) * uy;
          if (d < 0.0) {
            current[j].x_m -= d * ux;
            current[j].y_m -= d * uy;
          }
        }
        px = current[j].x_m;
        py = current[j].y_m;
      }
    }
    Trajectory candidate(current);
    if (!candidate.Validate(2).empty()) break;
    tracked = TrackedPosesEgo(ego, candidate, k, num_states, vehicle, lqr);
    const double miss = LargestMiss(plan_ego, tracked);
    if (miss < r.max_miss_after_m) {
      r.plan_ego = candidate;
      r.max_miss_after_m = miss;
    }
  }
  return r;
}

}  // namespace wrft::harness
