// Fixed-point pre-shaping of a plan for the LQR tracker, across the plan's path.
#include "harness/eval/tracker_inverse.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/pose2.h"
#include "scoring/trajectory_sim.h"

namespace wrft::harness {
namespace {

constexpr double kDtS = 0.1;
constexpr int kNumStates = 41;

// Per plan point within the simulated 4 s, the index of the simulated state at its time (the
// points past it are not shaped: the scorer does not read them); empty when one is off the grid.
std::vector<int> StateIndices(const Trajectory& plan) {
  std::vector<int> k;
  for (const TrajectoryPoint& p : plan.points()) {
    const double steps = p.t_s / kDtS;
    const int i = static_cast<int>(std::lround(steps));
    if (std::abs(steps - i) > 1e-6 || i < 1) return {};
    if (i >= kNumStates) break;
    k.push_back(i);
  }
  return k;
}

// The tracked states' poses at the plan's times, in the ego frame.
std::vector<Pose2> TrackedPosesEgo(const EgoState& ego, const Trajectory& plan,
                                   const std::vector<int>& k, const scoring::VehicleParams& vehicle,
                                   const scoring::LqrParams& lqr) {
  const std::vector<scoring::SimState> s =
      scoring::SimulatePlan(ego, plan, kNumStates, kDtS, vehicle, lqr);
  std::vector<Pose2> out;
  for (int i : k) {
    out.push_back(WorldToEgo(ego.X_W_rear_axle, Pose2{s[i].x_m, s[i].y_m, s[i].heading_rad}));
  }
  return out;
}

// How far (x, y) lies from `pose` across its heading, along its left normal (m; left positive).
double AcrossM(const TrajectoryPoint& pose, double x, double y) {
  return (x - pose.x_m) * -std::sin(pose.yaw_rad) + (y - pose.y_m) * std::cos(pose.yaw_rad);
}

// The largest miss of the tracked poses from the target's: the distance, or with across_only
// its part across the target pose's heading.
double LargestMiss(const Trajectory& target, const std::vector<Pose2>& tracked, bool across_only) {
  double worst = 0.0;
  for (size_t j = 0; j < tracked.size(); ++j) {
    const double miss_m =
        across_only ? std::abs(AcrossM(target[j], tracked[j].x, tracked[j].y))
                    : std::hypot(tracked[j].x - target[j].x_m, tracked[j].y - target[j].y_m);
    worst = std::max(worst, miss_m);
  }
  return worst;
}

}  // namespace

TrackerInverseResult InvertTracker(const EgoState& ego, const Trajectory& plan_ego,
                                   const scoring::VehicleParams& vehicle,
                                   const scoring::LqrParams& lqr,
                                   const TrackerInverseOptions& options) {
  TrackerInverseResult r{plan_ego, 0.0, 0.0};
  if (options.iterations <= 0 || !plan_ego.Validate(2).empty()) return r;
  const std::vector<int> k = StateIndices(plan_ego);
  if (k.empty()) return r;
  std::vector<Pose2> tracked = TrackedPosesEgo(ego, plan_ego, k, vehicle, lqr);
  r.max_miss_before_m = r.max_miss_after_m =
      LargestMiss(plan_ego, tracked, options.judge_across_only);

  // How far each pose may move and turn: capped by a share of the plan's arc length up to it, so
  // a standing or creeping plan, which the tracker cannot steer anywhere, is hardly moved.
  std::vector<double> shift_cap_m, turn_cap_rad;
  double arc_m = 0.0, px = 0.0, py = 0.0;
  for (const TrajectoryPoint& q : plan_ego.points()) {
    arc_m += std::hypot(q.x_m - px, q.y_m - py);
    px = q.x_m;
    py = q.y_m;
    shift_cap_m.push_back(std::min(options.max_shift_m, options.shift_per_arc * arc_m));
    turn_cap_rad.push_back(options.max_turn_rad * std::min(1.0, arc_m / options.full_turn_arc_m));
  }

  std::vector<TrajectoryPoint> current = plan_ego.points();
  for (int it = 0; it < options.iterations; ++it) {
    for (size_t j = 0; j < k.size(); ++j) {
      const TrajectoryPoint& want = plan_ego[j];
      // Along the left normal of the planned heading, the new offset is the old one plus the
      // tracked motion's miss.
      const double nx = -std::sin(want.yaw_rad), ny = std::cos(want.yaw_rad);
      const double miss_m = -AcrossM(want, tracked[j].x, tracked[j].y);
      const double offset_m = AcrossM(want, current[j].x_m, current[j].y_m);
      const double across_m = std::clamp(offset_m + miss_m, -shift_cap_m[j], shift_cap_m[j]);
      current[j].x_m = want.x_m + across_m * nx;
      current[j].y_m = want.y_m + across_m * ny;
      const double turn_rad = WrapAngle(current[j].yaw_rad - want.yaw_rad +
                                        WrapAngle(want.yaw_rad - tracked[j].yaw_rad));
      current[j].yaw_rad =
          WrapAngle(want.yaw_rad + std::clamp(turn_rad, -turn_cap_rad[j], turn_cap_rad[j]));
    }
    const Trajectory candidate(current);
    tracked = TrackedPosesEgo(ego, candidate, k, vehicle, lqr);
    const double miss_m = LargestMiss(plan_ego, tracked, options.judge_across_only);
    if (miss_m < r.max_miss_after_m) {
      r.plan_ego = candidate;
      r.max_miss_after_m = miss_m;
    }
  }
  return r;
}

}  // namespace wrft::harness
