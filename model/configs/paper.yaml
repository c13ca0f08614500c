# The paper's NAVSIM sizes: ResNet-34, 256 x 1024 stitched view (8 x 32 tokens), dim 256,
# N = 50 path points at 2 m, T = 8 poses at 0.5 s, K = 3 refinement iterations.
rig: navsim
rig_scale: 0.25
resnet_depth: 34
width_multiplier: 1.0
dim: 256
heads: 8
latent_mode: view_queries
queries_per_view: 6
geometry_encoder: builtin
geometry_dim: 128
path_points: 50
traj_points: 8
refinement_iterations: 3
deep_supervision: true
