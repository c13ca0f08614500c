// A plan pre-shaped for the tracker that will drive it: the LQR tracker and bicycle model (what
// the closed loop executes and what the scorer simulates) lag a plan on bends and under
// braking, so the driven motion is not the plan. Here the plan's poses are moved, a few fixed
// iterations, by how far the tracked motion misses each of them, so that the motion the tracker
// makes of the returned plan passes through the original plan's poses (within what the
// vehicle can do). Frames: plans in the ego frame at planning time; the simulation in world.
#pragma once

#include "core/ego_state.h"
#include "core/trajectory.h"
#include "scoring/lqr_tracker.h"
#include "scoring/vehicle_params.h"

namespace wrft::harness {

struct TrackerInverseOptions {
  int iterations = 2;          // fixed-point steps; 0 leaves the plan as it is
  double max_shift_m = 2.0;    // no pose moves further than this from the original plan's
  double max_turn_rad = 0.35;  // nor turns further than this
  bool lateral_only = false;   // move poses only across the plan's heading (its speed profile stays)
  bool correct_heading = true;
  double shift_per_arc = 0.25;   // and no further than this share of the plan's arc length to it
  double full_turn_arc_m = 5.0;  // the turn cap grows linearly with that arc length up to here
  bool monotonic = false;
  bool along_only_when_ahead = false;  // along the heading, only pull back (never speed up)
};

struct TrackerInverseResult {
  Trajectory plan_ego;             // what to hand the tracker
  double max_miss_before_m = 0.0;  // largest distance tracked motion <-> plan pose, original plan
  double max_miss_after_m = 0.0;   // the same for the returned plan (never larger than before)
};

// The plan whose tracked motion from `ego` (scoring::SimulatePlan at 0.1 s) best meets
// `plan_ego`'s poses at their times. An invalid plan, or one whose times do not fall on the 0.1 s
// grid within the 4 s horizon simulated, is returned as it is. Of the iterates, the one with the
// smallest largest miss is returned (the original plan when none is better).
TrackerInverseResult InvertTracker(const EgoState& ego, const Trajectory& plan_ego,
                                   const scoring::VehicleParams& vehicle,
                                   const scoring::LqrParams& lqr,
                                   const TrackerInverseOptions& options);

}  // namespace wrft::harness
