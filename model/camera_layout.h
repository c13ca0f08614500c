// Where each camera's image sits in the model's input views: the NAVSIM stitched view puts the
// three cameras side by side in one view; nuScenes keeps one view per camera (with padding).
// Built from core's CameraRig, so the model projects exactly as the renderer draws.
#pragma once

#include <vector>

#include "core/camera_rig.h"

namespace wrft::model {

struct CameraLayout {
  CameraRig rig;
  int num_views = 1;
  int view_height_px = 0;
  int view_width_px = 0;
  std::vector<int> view_of_camera;  // [camera] -> view index
  std::vector<int> x0_px;           // [camera] column of the camera's first pixel in its view
  std::vector<int> y0_px;           // [camera] row of the camera's first pixel (padding)
};

// All cameras side by side in one view, in rig order (heights must agree).
CameraLayout StitchedLayout(const CameraRig& rig);
// One view per camera, each padded by pad_top_px / pad_bottom_px rows.
CameraLayout SeparateLayout(const CameraRig& rig, int pad_top_px, int pad_bottom_px);

}  // namespace wrft::model
