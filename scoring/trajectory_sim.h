// Turns a plan into what NAVSIM scores: the plan (ego frame) becomes a 0.1 s reference in world,
// which the LQR tracker and bicycle model then execute from the current ego state.
#pragma once

#include <vector>

#include "core/ego_state.h"
#include "core/trajectory.h"
#include "scoring/lqr_tracker.h"
#include "scoring/sim_state.h"

namespace wrft::scoring {

// The simulated initial state: pose, velocity, acceleration, yaw rate, yaw acceleration and
// steering angle from the ego status (each 0 where the status leaves it out, docs/scoring.md);
// the steering rate 0 (NAVSIM's ego status has none).
SimState InitialSimState(const EgoState& ego);

// Reference poses in world at t = 0, dt, ..., (num_states - 1) dt: the ego pose, then the plan's
// poses, x and y interpolated linearly in time, heading unwrapped over the knots; past the last
// pose it is held. `traj_ego` must be valid (core Trajectory::Validate) with times > 0.
std::vector<Pose2> BuildReferencePoses(const EgoState& ego, const Trajectory& traj_ego,
                                       int num_states, double dt_s);

// BuildReferencePoses + TrackReference: num_states simulated states, the first the initial state.
std::vector<SimState> SimulatePlan(const EgoState& ego, const Trajectory& traj_ego, int num_states,
                                   double dt_s, const VehicleParams& vehicle,
                                   const LqrParams& params);

}  // namespace wrft::scoring
