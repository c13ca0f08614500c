#include "model/losses.h"

namespace wrft::model {

namespace F = torch::nn::functional;

torch::Tensor LaplaceNll(const torch::Tensor& mu, const torch::Tensor& b, const torch::Tensor& y) {
  return (torch::log(2.0 * b) + (y - mu).abs() / b).sum(-1).mean();
}

torch::Tensor MaskedL1(const torch::Tensor& pred, const torch::Tensor& target,
                       const torch::Tensor& mask) {
  const torch::Tensor m = mask.unsqueeze(-1).expand_as(pred).to(pred.dtype());
  return ((pred - target).abs() * m).sum() / m.sum().clamp_min(1.0);
}

torch::Tensor DepthLoss(const torch::Tensor& predicted_log_depth, const torch::Tensor& depth_m) {
  const torch::Tensor finite = torch::isfinite(depth_m) & (depth_m > 0);
  const torch::Tensor log_depth =
      torch::where(finite, torch::log(depth_m.clamp_min(1e-3)), torch::zeros_like(depth_m));
  const int64_t h = predicted_log_depth.size(2), w = predicted_log_depth.size(3);
  const auto pool = F::AdaptiveAvgPool2dFuncOptions(std::vector<int64_t>{h, w});
  const torch::Tensor weight =
      F::adaptive_avg_pool2d(finite.to(log_depth.dtype()).unsqueeze(1), pool);
  const torch::Tensor target =
      F::adaptive_avg_pool2d((log_depth * finite).unsqueeze(1), pool) / weight.clamp_min(1e-6);
  const torch::Tensor mask = (weight > 0.5).to(log_depth.dtype());
  return ((predicted_log_depth - target).abs() * mask).sum() / mask.sum().clamp_min(1.0);
}

torch::Tensor SpeedChangeWeights(const torch::Tensor& ego_status, const torch::Tensor& traj,
                                 double horizon_s, double extra) {
  const torch::Tensor constant_speed_m = ego_status.select(1, 3) * horizon_s;
  const torch::Tensor expert_m = traj.select(1, traj.size(1) - 1).select(-1, 0);
  return 1.0 + extra * ((constant_speed_m - expert_m).abs() / 10.0).clamp_max(1.0);
}

torch::Tensor TurnWeights(const torch::Tensor& traj, double extra) {
  const torch::Tensor lateral_m = traj.select(1, traj.size(1) - 1).select(-1, 1);
  return 1.0 + extra * (lateral_m.abs() / 5.0).clamp_max(1.0);
}

torch::Tensor CrossTrackError(const torch::Tensor& pred, const torch::Tensor& gt,
                              const torch::Tensor& path_mask) {
  const torch::Tensor err = pred.narrow(-1, 0, 2) - gt.narrow(-1, 0, 2);
  torch::Tensor tx, ty, valid;
  if (gt.size(-1) >= 3) {
    tx = torch::cos(gt.select(-1, 2));
    ty = torch::sin(gt.select(-1, 2));
    valid = torch::ones_like(tx);
  } else {
    const int64_t n = gt.size(1);
    // The chord to the next point where both exist, else the chord from the previous one.
    const torch::Tensor step = gt.narrow(1, 1, n - 1) - gt.narrow(1, 0, n - 1);  // [B, n-1, 2]
    const torch::Tensor m = path_mask.defined() ? path_mask.to(gt.dtype())
                                                : torch::ones({gt.size(0), n}, gt.options());
    const torch::Tensor step_ok = m.narrow(1, 1, n - 1) * m.narrow(1, 0, n - 1);  // [B, n-1]
    const torch::Tensor none_ok = torch::zeros({gt.size(0), 1}, gt.options());
    const torch::Tensor none_step = torch::zeros({gt.size(0), 1, 2}, gt.options());
    const torch::Tensor fwd_ok = torch::cat({step_ok, none_ok}, 1);
    const torch::Tensor bwd_ok = torch::cat({none_ok, step_ok}, 1);
    const torch::Tensor chord =
        torch::where(fwd_ok.unsqueeze(-1) > 0, torch::cat({step, none_step}, 1),
                     torch::cat({none_step, step}, 1));
    const torch::Tensor both = ((fwd_ok + bwd_ok) > 0).to(gt.dtype()) * m;
    const torch::Tensor len = chord.norm(2, -1);
    valid = both * (len > 0.01).to(gt.dtype());
    tx = chord.select(-1, 0) / len.clamp_min(0.01);
    ty = chord.select(-1, 1) / len.clamp_min(0.01);
  }
  return (-ty * err.select(-1, 0) + tx * err.select(-1, 1)).abs() * valid;
}

torch::Tensor LeadLoss(const torch::Tensor& out, const torch::Tensor& label) {
  const torch::Tensor present = label.select(1, 0);
  const torch::Tensor speed_known = label.select(1, 3) * present;
  const torch::Tensor presence = F::binary_cross_entropy_with_logits(out.select(1, 0), present);
  const torch::Tensor gap_l1 = (out.select(1, 1) - label.select(1, 1) / kLeadGapScaleM).abs();
  const torch::Tensor speed_l1 = (out.select(1, 2) - label.select(1, 2) / kLeadSpeedScaleMps).abs();
  return presence + (gap_l1 * present).sum() / present.sum().clamp_min(1.0) +
         (speed_l1 * speed_known).sum() / speed_known.sum().clamp_min(1.0);
}

std::map<std::string, torch::Tensor> Losses(const PlanOutputs& out, const PlanTargets& tg,
                                            const WorldRftConfig& cfg) {
  std::map<std::string, torch::Tensor> l;
  const torch::Tensor zero = torch::zeros({}, out.traj.options());
  // Which iterations are supervised: all of them (deep supervision) or the last.
  auto supervised = [&](const std::vector<torch::Tensor>& its) {
    return cfg.deep_supervision ? its : std::vector<torch::Tensor>{its.back()};
  };
  torch::Tensor traj_loss = zero, path_loss = zero, target_loss = zero;
  const int64_t B = tg.traj.size(0), T = tg.traj.size(1);
  const torch::Tensor traj_weight =
      tg.trajectory_weight.defined()
          ? tg.trajectory_weight.to(out.traj.dtype()).unsqueeze(1).expand({B, T})
          : torch::ones({B, T}, out.traj.options());
  const auto traj_its = supervised(out.traj_iterations);
  const double ct = tg.cross_track_extra;
  for (const torch::Tensor& t : traj_its) {
    traj_loss = traj_loss + MaskedL1(t, tg.traj, traj_weight);
    if (ct > 0.0) {
      traj_loss = traj_loss + ct * (CrossTrackError(t, tg.traj) * traj_weight).sum() /
                                  traj_weight.sum().clamp_min(1e-6);
    }
  }
  traj_loss = traj_loss / static_cast<double>(traj_its.size());
  if (cfg.use_path) {
    const auto its = supervised(out.path_iterations);
    for (const torch::Tensor& p : its) {
      path_loss = path_loss + MaskedL1(p, tg.path, tg.path_mask);
      if (ct > 0.0) {
        const torch::Tensor m = tg.path_mask.to(p.dtype());
        path_loss = path_loss + ct * CrossTrackError(p, tg.path, tg.path_mask).sum() /
                                    m.sum().clamp_min(1.0);
      }
    }
    path_loss = path_loss / static_cast<double>(its.size());
  }
  if (cfg.use_target) {
    const torch::Tensor y = tg.traj.select(1, tg.traj.size(1) - 1).narrow(-1, 0, 2);  // last point
    const auto its = supervised(out.target_iterations);
    for (const torch::Tensor& mu : its) target_loss = target_loss + LaplaceNll(mu, out.target_b, y);
    target_loss = target_loss / static_cast<double>(its.size());
  }
  torch::Tensor semantic = zero;
  if (tg.semantic.defined()) {
    semantic = F::cross_entropy(out.semantic_logits, tg.semantic,
                                F::CrossEntropyFuncOptions().ignore_index(255));
  }
  torch::Tensor reconstruction = zero;
  if (cfg.use_world_model && tg.next_latent.defined() && out.next_latent.defined()) {
    reconstruction = F::mse_loss(out.next_latent, tg.next_latent.detach());
  }
  torch::Tensor lead = zero;
  if (cfg.lead_head && out.lead.defined() && tg.lead.defined()) lead = LeadLoss(out.lead, tg.lead);
  l["trajectory"] = traj_loss;
  l["path"] = path_loss;
  l["target"] = target_loss;
  l["semantic"] = semantic;
  l["reconstruction"] = reconstruction;
  l["total"] = cfg.weight_semantic * semantic + cfg.weight_reconstruction * reconstruction +
               cfg.weight_target * target_loss +
               cfg.weight_trajectory * (traj_loss + cfg.weight_path * path_loss) +
               cfg.weight_lead * lead;
  if (cfg.lead_head) l["lead"] = lead;
  return l;
}

}  // namespace wrft::model
