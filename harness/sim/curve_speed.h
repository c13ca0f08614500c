// How fast a human takes the road ahead: the speed at which the path's curvature gives a chosen
// lateral acceleration, with braking towards each curve at a comfortable deceleration. SUMO's own
// driver takes a junction at the connector's speed limit, which netconvert derives from a lateral
// acceleration of 5.5 m/s^2 (its --junctions.limit-turn-speed); the sumo-expert ego drives no
// faster than this cap instead (World, WorldOptions::ego_driven_by_sumo).
#pragma once

#include "scoring/path.h"

namespace wrft::harness {

struct CurveSpeedParams {
  double lateral_accel_mps2 = 3.0;   // a human's comfortable lateral acceleration in a turn
  double decel_mps2 = 1.5;           // comfortable braking towards a curve (the ego's IDM accel)
  double lookahead_m = 60.0;         // how far ahead curves are read
  double sample_step_m = 1.0;        // spacing of the curvature samples
  double curvature_window_m = 2.5;   // curvature = heading change over +-window / (2 window)
  double min_speed_mps = 2.0;        // never capped below this (a hairpin is still driven)
};

// Curvature (1/m, unsigned) of `path` at arc length s_m: the heading change between s_m -
// window and s_m + window over 2 window (clamped to the path).
double PathCurvaturePerM(const scoring::Path& path, double s_m, double window_m);

// The highest speed (m/s) at arc length s_m of `path` from which every curve within the lookahead
// can be reached braking at decel_mps2 and taken at lateral_accel_mps2: min over samples at
// distance d of sqrt(lateral_accel / curvature + 2 decel d), at least min_speed_mps. A path with
// no curve ahead gives +infinity.
double CurveSpeedCapMps(const scoring::Path& path, double s_m, const CurveSpeedParams& params = {});

}  // namespace wrft::harness
