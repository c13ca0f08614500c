#include "harness/train/tick_sample.h"

#include <stdexcept>
#include <string>

namespace wrft::train {

void AppendViewsRgb(const render::Frames& frames, bool stitched, int H, int W,
                    std::vector<uint8_t>* rgb) {
  std::vector<const render::CameraFrame*> views;
  if (stitched) {
    views.push_back(&frames.stitched);
  } else {
    for (const auto& c : frames.cameras) views.push_back(&c);
  }
  for (const render::CameraFrame* v : views) {
    if (v->height != H || v->width != W) {
      throw std::runtime_error("rendered view of " + std::to_string(v->height) + " x " +
                               std::to_string(v->width) + ", the model config expects " +
                               std::to_string(H) + " x " + std::to_string(W));
    }
    rgb->insert(rgb->end(), v->rgb.begin(), v->rgb.end());
  }
}

std::vector<AgentFuture> FuturesInEgoFrame(const scoring::ScoringScene& scene, const Pose2& X_WE) {
  return FuturesInEgoFrame(scene.agents, X_WE);
}

std::vector<AgentFuture> FuturesInEgoFrame(const std::vector<scoring::AgentTrack>& tracks,
                                           const Pose2& X_WE) {
  std::vector<AgentFuture> out;
  for (const scoring::AgentTrack& a : tracks) {
    AgentFuture f;
    f.cls = static_cast<uint8_t>(a.cls);
    f.length_m = static_cast<float>(a.length_m);
    f.width_m = static_cast<float>(a.width_m);
    f.present.assign(kFutureSteps, 0);
    f.pose.assign(3 * kFutureSteps, 0.0f);
    for (int j = 0; j < kFutureSteps && j < static_cast<int>(a.steps.size()); ++j) {
      if (!a.steps[j]) continue;
      const Pose2 X_EA = WorldToEgo(X_WE, a.steps[j]->X_W_center);
      f.present[j] = 1;
      f.pose[3 * j] = static_cast<float>(X_EA.x);
      f.pose[3 * j + 1] = static_cast<float>(X_EA.y);
      f.pose[3 * j + 2] = static_cast<float>(X_EA.yaw_rad);
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace wrft::train
