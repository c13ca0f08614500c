// --plan-blend (RftOptions::plan_blend): a group's samples as the episode would execute them,
// each blended across the path of the plan executed at the tick before (stage AC's path blend,
// harness/eval/plan_blend.h), so that GRPO rewards what the deployed policy drives.
#pragma once

#include <vector>

#include "harness/eval/plan_blend.h"

namespace wrft::train {

// samples_xy: G x T x 2 floats, rear-axle positions in the current ego frame at (j + 1) x
// interval_s. Returns them blended by weight (in [0, 1]) across previous's path; weight 0, or a
// previous plan BlendWithPreviousPlan does not use (empty, stale), leaves them as they are.
std::vector<float> SamplesAsExecuted(const float* samples_xy, int G, int T, double interval_s,
                                     const harness::PreviousPlan& previous, double weight);

}  // namespace wrft::train
