// --plan-blend (RftOptions::plan_blend): a group's samples as the episode would execute them,
// each blended across the path of the plan executed at the tick before (stage AC's path blend,
// harness/eval/plan_blend.h), so that GRPO rewards what the deployed policy drives.
#pragma once

#include <vector>

#include "core/pose2.h"
#include "core/trajectory.h"

namespace wrft::train {

// The plan executed before, in its own ego frame, where the ego stood then and now, and the time
// between (s); an empty plan at an episode's first tick.
struct PreviousPlan {
  Trajectory plan;
  Pose2 X_W_previous_ego, X_W_ego;
  double dt_s = 0.0;
};

// samples_xy: G x T x 2 floats, rear-axle positions in the current ego frame at (j + 1) x
// interval_s. Returns them blended by weight (in [0, 1]) across previous's path; weight 0, or a
// previous plan BlendWithPreviousPlan does not use (empty, stale), leaves them as they are.
std::vector<float> SamplesAsExecuted(const float* samples_xy, int G, int T, double interval_s,
                                     const PreviousPlan& previous, double weight);

}  // namespace wrft::train
