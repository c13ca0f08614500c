// Human-readable run reports: report.md (tables) and report.html (self-contained: summary,
// per-tag bars, per scenario a BEV plot of its worst window and, for camera policies, the camera
// mosaic there). Also the BEV plot itself.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/map.h"
#include "harness/eval/episode.h"

namespace wrft::harness {

struct BevInputs {
  Pose2 X_W_ego;  // the plot is centred on it, forward up
  std::vector<AgentBox> agents;
  const Trajectory* plan_ego = nullptr;
  const PolicyPlan* policy_plan = nullptr;  // target region and path (WorldRFT)
  const std::vector<Pose2>* executed_world = nullptr;
  std::string label;
};
// 600 x 600 px, 10 px per m (60 m x 60 m, 48 m ahead of the ego), a 10 m scale bar and a north
// arrow: lanes, agents, executed path (black), plan (red), ego (green),
// WorldRFT's spatial path (purple) and target region (orange, 1 b ellipse).
cv::Mat BevImage(const Map& map, const BevInputs& in);

// Lanes, agents at the worst window, that window's plan, the executed path, and for WorldRFT the
// target-region ellipse (1 b) and the spatial path, around the worst window's ego.
std::vector<uint8_t> BevPng(const Map& map, const EpisodeResult& episode);

void WriteReports(const std::string& out_dir, const nlohmann::json& summary,
                  const std::vector<nlohmann::json>& episodes);

}  // namespace wrft::harness
