# nuScenes' six surround cameras (1600 x 900, about 1266 px focal length) resized to 640 x 360 and
# padded to 384 x 640 rows, as WorldRFT's nuScenes setting; views are kept separate.
name: nuscenes
stitch:
  concatenate: false
  scale: 0.4
  pad: [12, 12]
cameras:
  - {name: front_left, image: [1600, 900], intrinsics: [1266, 1266, 800, 450], position_m: [1.5, 0.5, 1.55], yaw_deg: 55}
  - {name: front, image: [1600, 900], intrinsics: [1266, 1266, 800, 450], position_m: [1.7, 0.0, 1.55], yaw_deg: 0}
  - {name: front_right, image: [1600, 900], intrinsics: [1266, 1266, 800, 450], position_m: [1.5, -0.5, 1.55], yaw_deg: -55}
  - {name: back_left, image: [1600, 900], intrinsics: [1266, 1266, 800, 450], position_m: [1.0, 0.5, 1.55], yaw_deg: 110}
  - {name: back, image: [1600, 900], intrinsics: [800, 800, 800, 450], position_m: [0.0, 0.0, 1.55], yaw_deg: 180}
  - {name: back_right, image: [1600, 900], intrinsics: [1266, 1266, 800, 450], position_m: [1.0, -0.5, 1.55], yaw_deg: -110}
