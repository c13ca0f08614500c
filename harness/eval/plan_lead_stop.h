// A plan that stops short of a standing object its own lead head sees (model/worldrft_policy.h's
// LeadEstimate): a camera-only safety layer, since the plan is made by the network and the lead
// head reads the same images. Frames: the plan in the ego frame at planning time (rear axle, x
// forward), poses in order of time; gaps along the plan's path from the rear axle.
#pragma once

#include "core/trajectory.h"

namespace wrft::harness {

struct LeadStopOptions {
  double min_probability = 0.9;   // the head must be at least this sure that a lead is there
  double standing_below_mps = 3.0;  // and say that it moves slower than this
  double front_length_m = 4.049;  // rear axle to front bumper (the run's vehicle)
  double margin_m = 1.0;          // the bumper stops this far short of the lead's rear
};

// When the head says (probability >= min_probability) that an object slower than
// standing_below_mps lies gap_m ahead, every pose further along the plan's path (the polyline from
// the origin through its poses) than gap_m - front_length_m - margin_m (at least 0) is moved back
// along that path to that arc length, its heading interpolated along the segment it lands on; the
// time stays. So the plan stops where the bumper stays margin_m short, and a plan that already
// stops short is returned unchanged. Otherwise, and for an invalid plan (Validate), the plan is
// returned as it is.
Trajectory StopShortOfStandingLead(const Trajectory& plan_ego, double probability, double gap_m,
                                   double speed_mps, const LeadStopOptions& options);

}  // namespace wrft::harness
