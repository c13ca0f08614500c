#include "model/worldrft_policy.h"

#include <stdexcept>

#include "model/checkpoint.h"
#include "model/networks.h"
#include "model/plan_io.h"

namespace wrft::model {

struct WorldRftPolicy::Impl {
  WorldRft model{nullptr};
  CameraLayout layout;
  torch::Tensor previous_images;  // [1, V, 3, H, W] of the last plan (previous_frame_input)
};

torch::Tensor EgoStatusTensor(const std::vector<EgoStatusInput>& ego) {
  torch::Tensor t = torch::zeros({static_cast<int64_t>(ego.size()), 5});
  for (size_t i = 0; i < ego.size(); ++i) {
    const int command = ego[i].command == DrivingCommand::kLeft    ? 0
                        : ego[i].command == DrivingCommand::kRight ? 2
                                                                   : 1;
    t.index_put_({static_cast<int64_t>(i), command}, 1.0);
    t.index_put_({static_cast<int64_t>(i), 3}, ego[i].speed_mps);
    t.index_put_({static_cast<int64_t>(i), 4}, ego[i].accel_mps2);
  }
  return t;
}

PlanInputs MakePlanInputs(const CameraLayout& l, const std::vector<const uint8_t*>& views,
                          const EgoStatusInput& ego) {
  std::vector<torch::Tensor> images;
  for (const uint8_t* rgb : views) {
    torch::Tensor hwc = torch::from_blob(const_cast<uint8_t*>(rgb),
                                         {l.view_height_px, l.view_width_px, 3}, torch::kUInt8);
    images.push_back(hwc.permute({2, 0, 1}).to(torch::kFloat) / 255.0);
  }
  PlanInputs in;
  in.images = torch::stack(images).unsqueeze(0);  // [1, V, 3, H, W]
  in.ego_status = EgoStatusTensor({ego});
  return in;
}

WorldRftPlan PlanFromOutputs(const PlanOutputs& out, const WorldRftConfig& cfg, int64_t b) {
  WorldRftPlan plan;
  const torch::Tensor traj = out.traj[b].to(torch::kDouble).contiguous();
  std::vector<TrajectoryPoint> points;
  for (int i = 0; i < cfg.traj_points; ++i) {
    points.push_back({cfg.traj_interval_s * (i + 1), traj[i][0].item<double>(),
                      traj[i][1].item<double>(), traj[i][2].item<double>()});
  }
  plan.traj_ego = Trajectory(std::move(points));
  plan.target_mu_m = {out.target_mu[b][0].item<double>(), out.target_mu[b][1].item<double>()};
  plan.target_b_m = {out.target_b[b][0].item<double>(), out.target_b[b][1].item<double>()};
  const torch::Tensor path = out.path[b].to(torch::kDouble).contiguous();
  for (int i = 0; i < cfg.path_points; ++i)
    plan.path_ego.push_back({path[i][0].item<double>(), path[i][1].item<double>()});
  if (out.lead.defined()) {
    const torch::Tensor lead = out.lead[b].to(torch::kDouble);
    plan.has_lead = true;
    plan.lead.probability = torch::sigmoid(lead[0]).item<double>();
    plan.lead.gap_m = lead[1].item<double>() * kLeadGapScaleM;
    plan.lead.speed_mps = lead[2].item<double>() * kLeadSpeedScaleMps;
  }
  return plan;
}

WorldRftConfig CheckpointConfig(const std::string& path) { return ReadCheckpointConfig(path); }

WorldRftPolicy::WorldRftPolicy(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WorldRftPolicy::~WorldRftPolicy() = default;

std::unique_ptr<WorldRftPolicy> WorldRftPolicy::Load(const std::string& path,
                                                     const CameraLayout& layout, int num_threads) {
  if (num_threads > 0) torch::set_num_threads(num_threads);
  auto impl = std::make_unique<Impl>();
  impl->layout = layout;
  impl->model = LoadCheckpoint(path, layout);
  return std::unique_ptr<WorldRftPolicy>(new WorldRftPolicy(std::move(impl)));
}

const WorldRftConfig& WorldRftPolicy::config() const { return impl_->model->config; }

WorldRftPlan WorldRftPolicy::Plan(const std::vector<const uint8_t*>& views,
                                  const EgoStatusInput& ego) {
  const CameraLayout& l = impl_->layout;
  if (static_cast<int>(views.size()) != l.num_views) {
    throw std::invalid_argument("WorldRftPolicy::Plan: got " + std::to_string(views.size()) +
                                " views, the layout has " + std::to_string(l.num_views));
  }
  torch::NoGradGuard no_grad;
  PlanInputs in = MakePlanInputs(l, views, ego);
  const torch::Tensor current = in.images;
  in.images = ModelImages(impl_->model->config, current, impl_->previous_images);
  const PlanOutputs out = impl_->model->forward(in, kPlanOnly);
  if (impl_->model->config.previous_frame_input) impl_->previous_images = current;
  return PlanFromOutputs(out, impl_->model->config);
}

void WorldRftPolicy::BeginEpisode() { impl_->previous_images = torch::Tensor(); }

}  // namespace wrft::model
