// WorldRFT's training losses (docs/worldrft.md), each returned by name.
#pragma once

#include <map>
#include <string>

#include "model/networks.h"

namespace wrft::model {

struct PlanTargets {
  torch::Tensor traj;         // [B, T, 3] ground-truth poses, ego frame
  torch::Tensor path;         // [B, N, 2] ground-truth path at path_spacing_m
  torch::Tensor path_mask;    // [B, N] 1 where the path exists
  torch::Tensor semantic;     // [B * V, H, W] int64 class ids, 255 = ignore; undefined: no L_sem
  torch::Tensor next_latent;  // [B, L, D] encoder latent of the next frame (detached); optional
  // [B, 4] the lead head's label (harness/train/lead_label.h): present (0 / 1), gap (m), speed
  // (m/s), speed known (0 / 1); undefined: no lead loss.
  torch::Tensor lead;
  // [B] weight of each sample's trajectory term (a weighted mean over the batch); undefined: 1.
  torch::Tensor trajectory_weight;
  // > 0: the trajectory and path terms add this x the mean cross-track error (model::
  // CrossTrackError: the part of each point's error across the ground truth's direction there),
  // so a plan beside the lane costs more than one as far ahead or behind on it. 0: the paper's L1.
  double cross_track_extra = 0.0;
};

// Weights that make the frames where the expert changes speed count more in imitation: 1 +
// extra * min(1, |v T - x_T| / 10 m), where v is the ego's speed (ego_status [B, 5], column 3),
// x_T the expert's forward displacement at its last pose (traj [B, T, 3]) and T horizon_s. At
// constant speed the weight is 1; braking to a stop from 10 m/s within 4 s gives 1 + extra.
// Most frames cruise, and a planner whose trajectory is a residual over constant speed learns to
// keep its speed from them (it drove into stopped cars it could see).
torch::Tensor SpeedChangeWeights(const torch::Tensor& ego_status, const torch::Tensor& traj,
                                 double horizon_s, double extra);
// The same for turning: 1 + extra * min(1, |y_T| / 5 m), y_T the expert's lateral displacement at
// its last pose (traj [B, T, 3]). A straight drive gives 1, a curve or a turn that ends 5 m or
// more to the side 1 + extra. The trajectory is a residual over a straight prior, and a planner
// that under-fits curves cuts them short towards it (it drifted to the outside of rural curves).
torch::Tensor TurnWeights(const torch::Tensor& traj, double extra);

// |(pred - gt) . n| per point, n the unit normal of the ground truth's direction at that point:
// from its yaw for poses (pred, gt [B, P, 3]: x, y, yaw) or, for a path (pred, gt [B, P, 2]), from
// the chord to the next point (where that is masked or absent: from the previous point). Returns
// [B, P]; a masked path point (path_mask [B, P], 1 where it exists; undefined: all), or one with
// no unmasked neighbour or a chord under 1 cm, gives 0.
torch::Tensor CrossTrackError(const torch::Tensor& pred, const torch::Tensor& gt,
                              const torch::Tensor& path_mask = torch::Tensor());

// Laplace NLL per dimension log(2 b) + |y - mu| / b, summed over the 2 dims, mean over batch.
torch::Tensor LaplaceNll(const torch::Tensor& mu, const torch::Tensor& b, const torch::Tensor& y);
// Mean absolute error over the entries where mask (broadcast over the last dim) is 1.
torch::Tensor MaskedL1(const torch::Tensor& pred, const torch::Tensor& target,
                       const torch::Tensor& mask);

// Geometry-encoder pretraining: L1 between predicted log depth [B, 1, h, w] and the log of the
// rendered depth [B, H, W] (m; +inf or <= 0 where there is no surface, masked), the latter
// average-pooled to the prediction's resolution over finite pixels.
torch::Tensor DepthLoss(const torch::Tensor& predicted_log_depth, const torch::Tensor& depth_m);

// The lead head's loss: binary cross-entropy on presence, plus where a lead is present the L1 of
// its gap (in kLeadGapScaleM) and, where known, its speed (in kLeadSpeedScaleMps); the L1 terms
// are means over the samples that have them. outputs_lead [B, 3] as PlanOutputs::lead.
torch::Tensor LeadLoss(const torch::Tensor& outputs_lead, const torch::Tensor& label);

// Keys: semantic, reconstruction, target, path, trajectory, total (and lead, with config.lead_head
// and a lead label) (weights from the config;
// with deep supervision the path / trajectory / target terms average over all iterations).
std::map<std::string, torch::Tensor> Losses(const PlanOutputs& outputs, const PlanTargets& targets,
                                            const WorldRftConfig& config);

}  // namespace wrft::model
