# Ablation rung 'no_world_model' (results/ablation.md): model/configs/tiny.yaml with one component removed.
rig: navsim
rig_scale: 0.0625
resnet_depth: 18
width_multiplier: 0.25
dim: 64
heads: 4
latent_mode: view_queries
queries_per_view: 6
geometry_encoder: builtin
geometry_dim: 32
path_points: 50
traj_points: 8
refinement_iterations: 3
deep_supervision: true
use_world_model: false
