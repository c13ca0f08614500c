// A plan pre-shaped for the tracker that will drive it: the LQR tracker and bicycle model (what
// the closed loop executes and what the scorer simulates) lag a plan on bends, so the driven box
// leaves the plan's path. Here each of the plan's poses is moved across its own heading, a few
// fixed iterations, by how far the tracked motion misses it across that heading (its heading by
// how far the tracked heading misses), so that the motion the tracker makes of the returned plan
// runs along the original plan's path. How far along the path each pose lies (the speed profile)
// is left alone. Frames: plans in the ego frame at planning time; the simulation in world.
#pragma once

#include "core/ego_state.h"
#include "core/trajectory.h"
#include "scoring/lqr_tracker.h"
#include "scoring/vehicle_params.h"

namespace wrft::harness {

struct TrackerInverseOptions {
  int iterations = 2;            // fixed-point steps; 0: the plan as it is, nothing simulated
  double max_shift_m = 2.0;      // no pose moves further than this from the original plan's
  double shift_per_arc = 0.25;   // nor further than this share of the plan's arc length to it
  double max_turn_rad = 0.35;    // no pose turns further than this from the original heading
  double full_turn_arc_m = 5.0;  // the turn cap grows linearly with that arc length up to here
  // How the iterates are judged: false, by the largest distance of a tracked pose from the plan's
  // (so a plan whose largest miss is the tracker running behind may stay unshaped); true, by
  // the largest part of it across the planned heading, the part the shaping moves.
  bool judge_across_only = false;
};

struct TrackerInverseResult {
  Trajectory plan_ego;             // what to hand the tracker
  // The largest miss (as judge_across_only measures it) of the tracked motion from the plan's
  // poses: of the original plan, and of the returned one (never larger); 0 when not simulated.
  double max_miss_before_m = 0.0;
  double max_miss_after_m = 0.0;
};

// The plan whose tracked motion from `ego` (scoring::SimulatePlan, 41 states at 0.1 s: what the
// scorer simulates) best meets `plan_ego`'s poses at their times. Poses past those 4 s (a 5 s
// plan's last two) are not moved. An invalid plan, or one with a time off the 0.1 s grid, is
// returned as it is. Of the iterates, the one with the smallest largest miss is returned (the
// original plan when none is better).
TrackerInverseResult InvertTracker(const EgoState& ego, const Trajectory& plan_ego,
                                   const scoring::VehicleParams& vehicle,
                                   const scoring::LqrParams& lqr,
                                   const TrackerInverseOptions& options);

}  // namespace wrft::harness
