# NAVSIM's three front cameras (front-left, front, front-right; 1920 x 1080, about 1545 px focal
# length), cropped as WorldRFT does (front 1024 x 1920, sides 1024 x 1088) and stitched along the
# width; scale 0.25 gives the 256 x 1024 view. Positions are relative to the rear axle (m).
name: navsim
stitch:
  scale: 0.25
cameras:
  - {name: front_left, image: [1920, 1080], intrinsics: [1545, 1545, 960, 540],
     position_m: [1.5, 0.35, 1.55], yaw_deg: 55, crop: [28, 28, 416, 416]}
  - {name: front, image: [1920, 1080], intrinsics: [1545, 1545, 960, 540],
     position_m: [1.7, 0.0, 1.55], yaw_deg: 0, crop: [28, 28, 0, 0]}
  - {name: front_right, image: [1920, 1080], intrinsics: [1545, 1545, 960, 540],
     position_m: [1.5, -0.35, 1.55], yaw_deg: -55, crop: [28, 28, 416, 416]}
