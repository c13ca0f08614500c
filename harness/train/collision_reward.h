// WorldRFT's RFT reward (docs/worldrft.md): per trajectory point, -1 where the ego box at that
// point overlaps an agent box at that time (FCL box-box test), else 0. A sample stays at -1 from
// its first overlapping point on: a crash ends the drive, whatever the plan does afterwards.
#pragma once

#include <vector>

#include "core/trajectory.h"
#include "harness/train/dataset.h"
#include "scoring/vehicle_params.h"

namespace wrft::train {

// The ego's heading (rad) at each of T points xy [T, 2] (ego frame): the direction from the
// previous point (the origin for the first), kept while it moves < 5 cm; a step more than 90
// degrees off the heading before it (the car backing up) gives the opposite of its direction.
// Before 2026-12-24 a backing step turned the heading round, so a reversing sample's box lay behind
// its rear axle and the space ahead of it, where the waiting car stands, was never checked.
std::vector<double> PointHeadings(const float* xy, int T);

// A sampled trajectory xy [T, 2] (ego frame) as a plan the episode or the scorer can take: poses
// at (i + 1) x interval_s with PointHeadings' headings.
Trajectory SampleAsPlan(const float* xy, int T, double interval_s);

// Which overlaps cost -1.
enum class CollisionRule {
  kAnyOverlap,  // every overlap (the paper's and the spec's reward)
  // NAVSIM's no-at-fault rules where they need no map: an overlap while the ego stands
  // (<= 0.05 m/s from the previous point) or with an agent behind it (the agent's centre more than
  // 150 degrees off the ego's heading, seen from the rear axle) is not the ego's fault and that
  // agent is ignored from then on, unless the agent stands (<= 0.05 m/s), which is the ego's
  // fault; every other contact counts (NAVSIM's lateral rule needs the lanes).
  kAtFault,
};

// samples_xy: G x T x 2 floats (ego frame at planning time, m), point j at (j + 1) x interval_s;
// agents' futures at 0.1 s from the same planning time. The ego's heading at a point is the
// direction from the previous point (the origin for the first), kept while it moves < 5 cm.
// Returns G x T rewards.
std::vector<float> CollisionRewards(const float* samples_xy, int G, int T, double interval_s,
                                    const std::vector<AgentFuture>& agents,
                                    const scoring::VehicleParams& vehicle = {},
                                    CollisionRule rule = CollisionRule::kAnyOverlap);

// NAVSIM's time-to-collision test as a reward (not the paper's): -1 from the first point where the
// ego, moving at that point's speed (from the previous point, at least the scorer's 0.005 m/s),
// has its box moved ahead along its heading by speed x each of the scorer's look-aheads (0, 0.3,
// 0.6, 0.9 s) overlapping an agent at that later time whose centre lies within 30 degrees of
// the ego's heading (seen from the rear axle); an agent met elsewhere is ignored from then on,
// as the scorer's TTC does (its lateral case needs the lanes and is left out). Same inputs and
// output as CollisionRewards.
std::vector<float> TimeToCollisionRewards(const float* samples_xy, int G, int T, double interval_s,
                                          const std::vector<AgentFuture>& agents,
                                          const scoring::VehicleParams& vehicle = {});

// A reward term combined into `rewards` (G x T) by the minimum, point by point: rewards[k] =
// min(rewards[k], weight x term[k]). The terms are 0 or -1 per point, so a point costs the
// largest weight among the terms that fail there: a collision (weight 1) still costs 1 where a
// term of weight 0.5 fails too. Throws std::invalid_argument when the sizes differ.
void CombineByMinimum(std::vector<float>& rewards, const std::vector<float>& term, double weight);

}  // namespace wrft::train
