// Small scenes built in the tests: a straight two-lane road along +x and agents on it.
#pragma once

#include <string>
#include <vector>

#include "core/trajectory.h"
#include "scoring/pdm_scorer.h"
#include "scoring/scene.h"

namespace wrft::scoring::testing {

inline constexpr double kLaneWidthM = 3.5;
// Lane 0 (right) spans y in [-3.5, 0], centered at y = -1.75; lane 1 spans [0, 3.5].
inline constexpr double kLane0CenterY = -1.75;
inline constexpr double kLane1CenterY = 1.75;

struct RoadSpec {
  double x_begin_m = -50.0;
  double x_end_m = 300.0;
  int num_lanes = 2;
  double speed_limit_mps = 10.0;
};

// Both lanes on one road segment "road", both on the route. Ego at (0, lane 0 center), yaw 0.
ScoringScene StraightRoadScene(double ego_speed_mps, const RoadSpec& road = {});

// An agent driving at constant velocity from X_W_center0, present for 51 steps at 0.1 s.
AgentTrack ConstantVelocityAgent(const std::string& id, AgentClass cls, const Pose2& X_W_center0,
                                 const Point2& velocity_world_mps, double length_m = 4.5,
                                 double width_m = 1.8);

// Ego-frame plan of 8 poses at 0.5 s from a function of time giving (x, y, yaw).
template <typename F>
Trajectory PlanFrom(F&& pose_at_time) {
  std::vector<TrajectoryPoint> pts;
  for (int i = 1; i <= 8; ++i) {
    const double t = 0.5 * i;
    const Pose2 p = pose_at_time(t);
    pts.push_back({t, p.x, p.y, p.yaw_rad});
  }
  return Trajectory(pts);
}

// Scores one plan the way `wrft score` does: PDM-Closed first (both its v1.1 and v2.2 choices),
// then the plan against it.
ProposalScore ScoreOne(const ScoringScene& scene, const Trajectory& plan);

// Straight ahead at constant speed.
Trajectory ConstantSpeedPlan(double speed_mps, double lateral_m = 0.0);

}  // namespace wrft::scoring::testing
