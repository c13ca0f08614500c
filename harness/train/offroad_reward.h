// A drivable-area term for the RFT reward (not the paper's; docs/worldrft.md): per trajectory
// point, -1 where a corner of the ego box at that point lies in no drivable polygon (NAVSIM's
// drivable-area test, corners FL, RL, RR, FR), from the first such point on, like a collision: a
// plan that leaves the road has failed, whatever it does afterwards.
#pragma once

#include <vector>

#include "core/pose2.h"
#include "scoring/map_index.h"
#include "scoring/vehicle_params.h"

namespace wrft::train {

// samples_xy: G x T x 2 floats, rear-axle positions in the ego frame X_W_ego at planning time (m);
// headings as the collision reward takes them (PointHeadings). Returns G x T rewards.
std::vector<float> OffRoadRewards(const float* samples_xy, int G, int T, const Pose2& X_W_ego,
                                  const scoring::PolygonLayer& drivable,
                                  const scoring::VehicleParams& vehicle = {});

}  // namespace wrft::train
