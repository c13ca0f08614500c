// WorldRFT configuration: one struct with the defaults (the `tiny` CPU/CI sizes), read from and
// written to YAML (model/configs/tiny.yaml, paper.yaml), validated in one place. No torch here.
#pragma once

#include <stdexcept>
#include <string>

namespace wrft::model {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WorldRftConfig {
  // Input: the rig's stitched view (navsim) or its separate views (nuscenes), at rig_scale.
  std::string rig = "navsim";
  double rig_scale = 0.0625;  // 0.0625: 64 x 256 (tiny); 0.25: 256 x 1024 (paper)

  // Image backbone (ResNet from scratch; no pretrained weights are available here).
  int resnet_depth = 18;           // 18, 34 or 50
  double width_multiplier = 0.25;  // channels of every stage scaled (1.0 = the paper's)
  int dim = 64;                    // token width (paper: 256)
  int heads = 4;

  // Latent: "view_queries" (LAW: queries_per_view learnable queries per camera attend to that
  // camera's tokens) or "all_tokens".
  std::string latent_mode = "view_queries";
  int queries_per_view = 6;
  int num_semantic_classes = 12;  // render/semantic.h

  // Geometry slot: "builtin" (wrft's small encoder, pretrained on rendered depth, then frozen),
  // a path to a frozen TorchScript encoder, or "none" (ablation: no geometry prior). TorchScript
  // contract: forward(images: Tensor[B, 3, H, W] float32 RGB in [0, 1]) -> Tensor[B, N, C] with
  // C = geometry_dim tokens (any N); an exported VGGT aggregator's last-layer tokens fit here.
  std::string geometry_encoder = "builtin";
  int geometry_dim = 32;

  // Hierarchical planning.
  bool use_target = true;
  bool use_path = true;
  int path_points = 50;  // N, at path_spacing_m
  double path_spacing_m = 2.0;
  int traj_points = 8;  // T, at traj_interval_s
  double traj_interval_s = 0.5;
  int refinement_iterations = 3;  // K; 0 = no refinement
  double refinement_alpha = 0.1;
  int sampling_offsets = 4;      // deformable samples per projected point
  bool deep_supervision = true;  // loss on every refinement iteration's outputs
  bool use_world_model = true;
  int world_decoder_layers = 2;

  // Loss weights (paper): 0.2 L_sem + 0.2 L_rec + 0.001 L_target + 1.0 L_traj (path + traj L1).
  double weight_semantic = 0.2;
  double weight_reconstruction = 0.2;
  double weight_target = 0.001;
  double weight_trajectory = 1.0;
  // The spatial path's share of L_traj (not the paper's: it sums the two L1s, weight 1). The
  // path's 50 points reach 100 m and its L1 starts at about 4.6 times the trajectory's
  // (results/ablation.md).
  double weight_path = 1.0;

  // RFT (GRPO): per-point log std bounds, clip range, coefficients (paper: 0.1 / 0.12 / 0.1).
  // The std is a sigmoid between the bounds: with KL and entropy both 0.1 their log-det and
  // entropy gradients cancel and the Mahalanobis term alone pushes the std up without limit, so
  // it is capped at 1 m (exploration about a third of a lane width) and floored at 5 cm.
  double log_std_min = -3.0;
  double log_std_max = 0.0;
  double grpo_clip_eps = 0.2;
  double kl_coef = 0.1;
  double reference_coef = 0.12;
  double entropy_coef = 0.1;
  int group_size = 10;

  // Whether the ego status's acceleration enters the planner (the spec's ego status: command,
  // speed, acceleration). false: it is zeroed before the ego embedding, in training and driving
  // alike, so a plan cannot copy the current acceleration (docs/worldrft.md, "Inputs"). Last
  // field: checkpoints written before it existed load as true.
  bool ego_acceleration_input = true;

  // Whether the ego status's speed enters the ego embedding. false: it is zeroed there, in training
  // and driving alike; the kinematic priors still extend the current speed (the plan's residuals
  // start from it), but what the planner makes of the scene cannot be keyed on the speed it
  // already drives (docs/worldrft.md, "Inputs"). Checkpoints written before it existed load as
  // true.
  bool ego_speed_input = true;

  // The prior the trajectory and target heads predict residuals over. "straight": constant speed
  // straight ahead (the first design). "path": constant speed along the spatial path the path
  // head predicted in the same pass (detached), yaw along its tangent, so that a bend the path
  // follows is in the trajectory before its head adds anything (docs/worldrft.md). Needs
  // use_path. Checkpoints written before it existed load as "straight".
  std::string trajectory_prior = "straight";

  // Whether the backbone also reads the previous planning tick's frame: its stem takes 6
  // channels per view, the current RGB and (current - previous), zeros at an episode's first
  // tick. One frame cannot tell a stopped car from a lead driving at the ego's speed; the
  // difference can (docs/worldrft.md, "Inputs"). The geometry prior reads the current frame
  // alone. Last field: checkpoints written before it existed load as false.
  bool previous_frame_input = false;

  // An auxiliary head on the trajectory query that predicts the object the ego follows: whether
  // one is in the path within 60 m, the gap to its rear and its ground speed (docs/worldrft.md,
  // "The lead head"). Its loss asks the planning query to carry what the trajectory must react
  // to; plans do not read the head. Last field: checkpoints written before it load as false.
  bool lead_head = false;
  double weight_lead = 0.5;  // the lead head's loss weight (training only)

  // Throws ConfigError naming the field and the valid range.
  void ValidateOrThrow() const;
};

// The fields that shape the network and its parameters. The others (loss weights, GRPO
// coefficients, deep supervision) are training choices: a checkpoint loads into a config that
// differs only in those.
bool IsTrainingOnlyField(const std::string& field);

// Reads a YAML file of overrides on top of the defaults; unknown keys are errors.
WorldRftConfig LoadConfigFile(const std::string& path);
WorldRftConfig ParseConfigYaml(const std::string& text, const std::string& source);
std::string ConfigToYaml(const WorldRftConfig& config);
// "tiny" / "paper" from model/configs, or a path.
WorldRftConfig LoadConfig(const std::string& name_or_path);
std::string ConfigsDir();

}  // namespace wrft::model
