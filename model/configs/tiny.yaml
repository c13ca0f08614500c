# CPU / CI size: trains on 2 cores on a few thousand frames. 64 x 256 stitched NAVSIM view
# (stride 32 gives 2 x 8 tokens), ResNet-18 at a quarter of its width, 64-wide tokens.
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
