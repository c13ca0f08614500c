#include "harness/train/tick_sample.h"

#include <cmath>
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

// The plan's pose at time t_s (linear between its points, yaw along the shorter arc); throws
// when the plan ends before t_s.
TrajectoryPoint PlanPoseAtTime(const Trajectory& plan, double t_s) {
  const auto& pts = plan.points();
  double t0 = 0.0, x0 = 0.0, y0 = 0.0, yaw0 = 0.0;  // the plan starts at the ego, t = 0
  for (const TrajectoryPoint& p : pts) {
    if (p.t_s >= t_s - 1e-9) {
      const double u = p.t_s - t0 > 1e-12 ? (t_s - t0) / (p.t_s - t0) : 1.0;
      const double dyaw = std::remainder(p.yaw_rad - yaw0, 2.0 * M_PI);
      return {t_s, x0 + u * (p.x_m - x0), y0 + u * (p.y_m - y0), yaw0 + u * dyaw};
    }
    t0 = p.t_s;
    x0 = p.x_m;
    y0 = p.y_m;
    yaw0 = p.yaw_rad;
  }
  throw std::runtime_error("the label plan ends at " + std::to_string(t0) +
                           " s, the model needs poses up to " + std::to_string(t_s) + " s");
}

}  // namespace wrft::train
