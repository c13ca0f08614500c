// A no-reversing term for the RFT reward (not the paper's; docs/worldrft.md, "Reversing"): per
// trajectory point, -1 from the first point that lies behind the plan's start, like a collision.
// A car in traffic does not back up, and the privileged expert never does; but where the recorded
// futures bring an agent close, a sample that backs away from it avoids the collision and TTC
// costs, so without this term GRPO teaches the planner to reverse (docs/worldrft.md measures it).
#pragma once

#include <vector>

namespace wrft::train {

// How far behind its start (m, along the ego's heading at planning time) a point may lie before
// the plan counts as reversing: the imitation policy's stopping plans scatter a few centimetres.
inline constexpr double kReverseToleranceM = 0.25;

// samples_xy: G x T x 2 floats, rear-axle positions in the ego frame at planning time (m; +x
// ahead). Point j reverses when x_j < -tolerance_m. Returns G x T rewards: -1 from a sample's first
// reversing point on, 0 before it and for a sample that never reverses. Within a plan's 4 s no
// forward-driving car gets behind its start line (that takes a turn of more than 180 degrees).
std::vector<float> ReverseRewards(const float* samples_xy, int G, int T,
                                  double tolerance_m = kReverseToleranceM);

}  // namespace wrft::train
