// A plan held to forward motion: a road car's planner never engages reverse, but a learned plan
// may back up (GRPO taught the shipped RFT checkpoint to back away from traffic it waits for;
// model/weights/README.md, stages AA and AR). Frames: the plan in the ego frame at planning
// time (rear axle, x forward), poses in order of time.
#pragma once

#include "core/trajectory.h"

namespace wrft::harness {

// The plan with every pose that lies behind the last pose kept, measured along that kept pose's
// heading, replaced by the kept pose (its position and heading; the time stays). The ego's own
// pose (the origin, heading 0) is the first one kept. So a plan that backs up stands where it
// was, and a pose ahead of where it stands is kept as planned. An invalid plan (Validate) is
// returned as it is.
Trajectory HoldForward(const Trajectory& plan_ego);

}  // namespace wrft::harness
