# tiny (model/configs/tiny.yaml) with the previous planning tick's frame as input: the backbone's
# stem reads the current RGB and (current - previous) per view (docs/worldrft.md, "Inputs").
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
previous_frame_input: true
