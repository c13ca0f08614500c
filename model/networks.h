// WorldRFT in LibTorch (docs/worldrft.md): backbone, spatial-aware world encoder with the
// geometry slot, hierarchical planner with local-aware iterative refinement, latent world
// decoder. Internal to model/ and the training sources in harness/ (it includes torch).
#pragma once

#include <torch/script.h>
#include <torch/torch.h>

#include <string>
#include <vector>

#include "model/camera_layout.h"
#include "model/config.h"

namespace wrft::model {

// ---- Backbone ---------------------------------------------------------------------------
struct ResNetImpl : torch::nn::Module {
  ResNetImpl(int depth, double width_multiplier, int in_channels = 3);
  torch::Tensor forward(torch::Tensor images);  // [B, in, H, W] -> [B, C, H / 32, W / 32]
  // The outputs of the four stages: strides 4, 8, 16, 32.
  std::vector<torch::Tensor> ForwardStages(torch::Tensor images);
  int out_channels = 0;
  std::vector<int> stage_channels;  // channels of each stage's output
  std::vector<int> stage_ends;      // index one past each stage's last block
  torch::nn::Sequential stem{nullptr}, stages{nullptr};
};
TORCH_MODULE(ResNet);

// ---- Geometry slot ----------------------------------------------------------------------
// wrft's own geometry encoder: a small CNN to stride 32 with a depth head for pretraining on
// rendered depth; frozen (requires_grad false, eval) while the planner trains. The depth head reads
// every stage (each upsampled to stride 4 and summed), so depth pretraining trains every stage
// whose stride-32 tokens are fused.
struct GeometryEncoderImpl : torch::nn::Module {
  explicit GeometryEncoderImpl(int dim);
  torch::Tensor forward(torch::Tensor images);       // -> tokens [B, h * w, dim]
  torch::Tensor PredictDepth(torch::Tensor images);  // -> log depth [B, 1, H / 4, W / 4]
  torch::Tensor Features(torch::Tensor images);      // [B, dim, H / 32, W / 32]
  torch::nn::ModuleList body{nullptr};               // 5 stride-2 conv + ReLU stages
  torch::nn::ModuleList depth_laterals{nullptr};     // 1x1 conv per stage from stride 4 on
  torch::nn::Sequential depth_head{nullptr};
};
TORCH_MODULE(GeometryEncoder);

// ---- Outputs and inputs -------------------------------------------------------------------
struct PlanOutputs {
  torch::Tensor target_mu;        // [B, 2] ego frame, m
  torch::Tensor target_b;         // [B, 2] Laplace scale, m, > 0
  torch::Tensor path;             // [B, N, 2] ego frame, m
  torch::Tensor traj;             // [B, T, 3] (x, y, yaw) ego frame
  torch::Tensor traj_log_std;     // [B, T, 2] per-point log std of x, y (RFT)
  torch::Tensor latent;           // [B, L, D]
  torch::Tensor next_latent;      // [B, L, D] world decoder's prediction (undefined if off)
  torch::Tensor semantic_logits;  // [B * V, classes, H / 4, W / 4], decoded from the fused tokens
  // [B, 3] the lead head's raw outputs (config.lead_head; undefined otherwise): the logit that an
  // object is in the path within 60 m, its gap / kLeadGapScaleM and its speed / kLeadSpeedScaleMps.
  torch::Tensor lead;
  // Per refinement iteration (index 0 = before refinement) for deep supervision.
  std::vector<torch::Tensor> traj_iterations, path_iterations, target_iterations;
};

struct PlanInputs {
  torch::Tensor images;      // [B, V, 3, H, W] float in [0, 1]; with previous_frame_input
                             // [B, V, 6, H, W] (ModelImages)
  torch::Tensor ego_status;  // [B, 5]: command one-hot (left, straight, right), speed m/s, accel
                             // m/s^2 (raw SI; the model scales them)
};

// What a forward computes beside the plan (target, path, trajectory and its std): the outputs
// only imitation's losses read. Leaving them out changes no plan value.
struct ForwardParts {
  bool semantic = true;     // semantic_logits (L_sem)
  bool world_model = true;  // next_latent (L_rec), where the config has a world model
};
inline constexpr ForwardParts kPlanOnly{false, false};  // driving and GRPO

// What the perception half (cameras -> latent) gives the planner.
struct EncodedScene {
  torch::Tensor latent;           // [B, L, D]
  torch::Tensor local_maps;       // [B, V, D, H / 8, W / 8], sampled by the refinement
  torch::Tensor semantic_logits;  // as PlanOutputs'; undefined unless asked for
};

// ---- The model ----------------------------------------------------------------------------
// Refinement's local features at P points: the mean over the cameras that see each point.
struct LocalSamples {
  torch::Tensor per_point;    // [B, P, D]
  torch::Tensor point_valid;  // [B, P, 1] 1 where some camera sees the point
};

struct WorldRftImpl : torch::nn::Module {
  WorldRftImpl(const WorldRftConfig& config, const CameraLayout& layout);

  // Outputs left out by `parts` stay undefined tensors. Equals
  // PlanFromScene(EncodeScene(images, parts.semantic), ego_status, parts).
  PlanOutputs forward(const PlanInputs& inputs, ForwardParts parts = {});
  // The perception half: backbone, necks, geometry fusion, latent (and the semantic head).
  EncodedScene EncodeScene(const torch::Tensor& images, bool semantic);
  // The planning half: task queries, target / path / trajectory heads, refinement, variance
  // head (and the world decoder); ego_status [B, 5] as PlanInputs'.
  PlanOutputs PlanFromScene(const EncodedScene& scene, const torch::Tensor& ego_status,
                            ForwardParts parts = {});
  // The parameters of the perception half (what EncodeScene reads), in registration order.
  std::vector<torch::Tensor> EncoderParameters();
  // The encoder's latent alone (targets for L_rec come from the next frame, without gradient).
  torch::Tensor EncodeLatent(torch::Tensor images);

  // Loads a frozen TorchScript geometry encoder (config.geometry_encoder is a path).
  void LoadTorchScriptGeometry(const std::string& path);
  // Freezes the builtin geometry encoder (after its depth pretraining).
  void FreezeGeometry();

  WorldRftConfig config;
  CameraLayout layout;

  ResNet backbone{nullptr};
  torch::nn::Conv2d neck{nullptr};
  torch::nn::Conv2d local_neck{nullptr};  // stride-8 stage -> D, for local-aware refinement
  torch::Tensor position_embedding;  // [1, V * h * w, D]
  GeometryEncoder geometry{nullptr};
  torch::jit::Module geometry_script;
  bool has_geometry_script = false;
  torch::nn::Linear geometry_projection{nullptr};
  torch::nn::MultiheadAttention fusion{nullptr};
  torch::nn::LayerNorm fusion_norm{nullptr};
  torch::Tensor view_queries;  // [cameras * q, D]
  torch::nn::MultiheadAttention latent_attention{nullptr};
  torch::nn::Sequential semantic_head{nullptr};

  torch::nn::Linear ego_embedding{nullptr};
  torch::Tensor task_queries;  // [3, D]: target, path, trajectory
  torch::nn::MultiheadAttention task_cross{nullptr};
  torch::nn::MultiheadAttention task_self{nullptr};
  torch::nn::LayerNorm task_norm1{nullptr}, task_norm2{nullptr};
  torch::nn::Sequential target_head{nullptr}, path_head{nullptr}, traj_head{nullptr};
  torch::nn::Sequential variance_head{nullptr};
  torch::nn::Sequential lead_head{nullptr};  // config.lead_head only (registered last)

  // Refinement, one set of modules per task (0 target, 1 path, 2 trajectory), shared by the K
  // iterations.
  torch::nn::ModuleList state_mlp{nullptr}, offset_mlp{nullptr}, uncertainty_mlp{nullptr},
      fusion_mlp{nullptr}, delta_mlp{nullptr};

  torch::nn::Sequential world_input{nullptr};
  torch::nn::TransformerEncoder world_decoder{nullptr};

  int feature_h = 0, feature_w = 0;  // stride-32 token grid of a view
  int local_h = 0, local_w = 0;      // stride-8 map of a view, sampled by the refinement

 private:
  torch::Tensor Encode(torch::Tensor images, torch::Tensor* local_maps,
                       torch::Tensor* semantic_logits);
  // Task `task`'s learned sampling offsets [B, P, S, 2] (feature-map pixels) around its points.
  torch::Tensor SampleOffsets(int task, const torch::Tensor& points_ego, const torch::Tensor& query,
                              const torch::Tensor& state);
  // Local features at points [B, P, 3] (ego frame, detached) moved by offsets [B, P, S, 2].
  LocalSamples SampleLocal(const torch::Tensor& points_ego, const torch::Tensor& offsets_px,
                           const torch::Tensor& local_maps);
};
TORCH_MODULE(WorldRft);

// ---- Camera projection in torch -------------------------------------------------------------
struct Projection {
  torch::Tensor grid;   // [B, P, C, 2] normalised view coordinates for grid_sample
  torch::Tensor valid;  // [B, P, C] inside camera c's image and in front of it
  torch::Tensor uv;     // [B, P, C, 2] pixel coordinates in the camera's own image
};
// Points in the ego frame [B, P, 3] -> each camera of the layout (core's pinhole model).
Projection ProjectToCameras(const CameraLayout& layout, const torch::Tensor& points_ego);

// Input scales: raw SI inputs are divided by these before entering a linear layer.
inline constexpr double kSpeedScaleMps = 10.0;
inline constexpr double kAccelScaleMps2 = 3.0;
inline constexpr double kPositionScaleM = 20.0;
// Output scale: the heads' and refinement's position residuals are in units of this.
inline constexpr double kResidualScaleM = 10.0;
// The lead head's gap and speed outputs are in units of these.
inline constexpr double kLeadGapScaleM = 20.0;
inline constexpr double kLeadSpeedScaleMps = 10.0;

// The images the network reads from the current frames [B, V, 3, H, W] in [0, 1] and the previous
// planning tick's (same shape; undefined at an episode's first tick): with
// config.previous_frame_input, [B, V, 6, H, W] = (current, current - previous), the difference
// zero where there is no previous frame; otherwise `current` itself.
torch::Tensor ModelImages(const WorldRftConfig& config, const torch::Tensor& current,
                          const torch::Tensor& previous);
// (current, current - previous) along the channel dimension 2, whatever the config says.
torch::Tensor StackPreviousFrame(const torch::Tensor& current, const torch::Tensor& previous);

// [B, 5] raw ego status -> speed / kSpeedScaleMps and acceleration / kAccelScaleMps2.
torch::Tensor ScaledEgoStatus(const torch::Tensor& ego_status);

// Poses at arc lengths arc_m [B, T] (m, >= 0) along the polyline that starts at the ego origin and
// runs through path_xy [B, N, 2] (ego frame, m): [B, T, 3] (x m, y m, yaw rad of the segment the
// pose lies on). Past the path's last point the last segment is extended; zero-length segments
// keep their own yaw well-defined by a tiny length floor. No gradient flows to the path.
torch::Tensor PosesAlongPath(const torch::Tensor& path_xy, const torch::Tensor& arc_m);

// Laplace scale activation: ELU(x) + 1 + 1e-3 (HiVT), positive and away from 0.
torch::Tensor LaplaceScale(const torch::Tensor& x);

int64_t CountParameters(torch::nn::Module& module, bool trainable_only);

}  // namespace wrft::model
