// What a planning tick contributes to a sample, shared by data collection and RFT state gathering:
// the model's input views and the agent futures in the ego frame.
#pragma once

#include <cstdint>
#include <vector>

#include "core/pose2.h"
#include "core/trajectory.h"
#include "harness/train/dataset.h"
#include "render/renderer.h"
#include "scoring/scene.h"

namespace wrft::train {

// The model's views (the stitched view, or each camera with its padding), each H x W x 3,
// appended to rgb; throws when a view is not H x W.
void AppendViewsRgb(const render::Frames& frames, bool stitched, int height_px, int width_px,
                    std::vector<uint8_t>* rgb);
// The scene's agent tracks over 0 .. 4 s (kFutureSteps at 0.1 s) in the ego frame X_W_ego.
std::vector<AgentFuture> FuturesInEgoFrame(const scoring::ScoringScene& scene, const Pose2& X_W_ego);
// The same for tracks (e.g. a what-if's futures).
std::vector<AgentFuture> FuturesInEgoFrame(const std::vector<scoring::AgentTrack>& tracks,
                                           const Pose2& X_W_ego);

// The plan's pose at time t_s (linear between its points, from the ego at t = 0; yaw along the
// shorter arc): a label at the model's poses. Throws when the plan ends before t_s.
TrajectoryPoint PlanPoseAtTime(const Trajectory& plan, double t_s);

}  // namespace wrft::train
