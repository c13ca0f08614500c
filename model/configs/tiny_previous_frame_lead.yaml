# tiny_previous_frame (model/configs/tiny_previous_frame.yaml) with the lead head: an auxiliary MLP on
# the trajectory query that predicts the lead's presence, gap and speed; plans do not read it
# (docs/worldrft.md, "The lead head"). The shipped checkpoints' config (model/weights/README.md).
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
lead_head: true
