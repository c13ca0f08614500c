# Top-down view for reports: a camera 80 m above the point 15 m ahead of the ego, looking down,
# forward at the top of the image; 512 x 512 px covering about 80 x 80 m.
name: bev
cameras:
  - {name: bev, image: [512, 512], intrinsics: [512, 512, 255.5, 255.5], position_m: [15.0, 0.0, 80.0], yaw_deg: 0, pitch_deg: 90}
