#include "model/worldrft_policy.h"

#include <stdexcept>

#include "model/checkpoint.h"
#include "model/networks.h"

namespace wrft::model {

struct WorldRftPolicy::Impl {
  WorldRft model{nullptr};
  CameraLayout layout;
};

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
  std::vector<torch::Tensor> images;
  for (const uint8_t* rgb : views) {
    torch::Tensor hwc = torch::from_blob(const_cast<uint8_t*>(rgb),
                                         {l.view_height_px, l.view_width_px, 3}, torch::kUInt8);
    images.push_back(hwc.permute({2, 0, 1}).to(torch::kFloat) / 255.0);
  }
  PlanInputs in;
  in.images = torch::stack(images).unsqueeze(0);  // [1, V, 3, H, W]
  in.ego_status = torch::zeros({1, 5});
  const int command = ego.command == DrivingCommand::kLeft    ? 0
                      : ego.command == DrivingCommand::kRight ? 2
                                                              : 1;
  in.ego_status.index_put_({0, command}, 1.0);
  in.ego_status.index_put_({0, 3}, ego.speed_mps);
  in.ego_status.index_put_({0, 4}, ego.accel_mps2);
  const PlanOutputs out = impl_->model->forward(in);
  const WorldRftConfig& cfg = impl_->model->config;
  WorldRftPlan plan;
  const torch::Tensor traj = out.traj[0].to(torch::kDouble).contiguous();
  std::vector<TrajectoryPoint> points;
  for (int i = 0; i < cfg.traj_points; ++i) {
    points.push_back({cfg.traj_interval_s * (i + 1), traj[i][0].item<double>(),
                      traj[i][1].item<double>(), traj[i][2].item<double>()});
  }
  plan.traj_ego = Trajectory(std::move(points));
  plan.target_mu_m = {out.target_mu[0][0].item<double>(), out.target_mu[0][1].item<double>()};
  plan.target_b_m = {out.target_b[0][0].item<double>(), out.target_b[0][1].item<double>()};
  const torch::Tensor path = out.path[0].to(torch::kDouble).contiguous();
  for (int i = 0; i < cfg.path_points; ++i)
    plan.path_ego.push_back({path[i][0].item<double>(), path[i][1].item<double>()});
  return plan;
}

}  // namespace wrft::model
