// The object the ego follows at a planning tick, read off a collected sample: the auxiliary
// label of WorldRFT's lead head (docs/worldrft.md, "The lead head"). No torch here.
#pragma once

#include "harness/train/dataset.h"

namespace wrft::train {

// Which agents count as "in the path": box centre within this distance (m) of the expert's
// spatial path, and at most this far (m) along it.
inline constexpr double kLeadLateralM = 1.75;
inline constexpr double kLeadMaxGapM = 60.0;
// The lead's speed is its displacement over this many 0.1 s steps of its future.
inline constexpr int kLeadSpeedSteps = 5;

struct LeadLabel {
  bool present = false;  // some agent stands or drives in the path within kLeadMaxGapM
  float gap_m = 0;       // along the path from the ego frame's origin (the rear axle) to the
                         // agent's centre, minus half the agent's length (its rear), clamped at 0
  float speed_mps = 0;   // the agent's ground speed over its first kLeadSpeedSteps steps (or
                         // as many as it stays in the recording)
  bool speed_known = false;  // false where the agent is recorded at the tick alone
};

// The nearest agent (by distance along the path) whose centre at the tick lies within
// kLeadLateralM of the sample's spatial path ground truth (its points up to the first masked one,
// joined from the ego frame's origin). A sample without a path point has no lead.
LeadLabel LeadOf(const Sample& sample);

}  // namespace wrft::train
