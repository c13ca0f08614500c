// Camera rigs as data (render/rigs/*.yaml or a user's file): raw camera geometry, the crop and
// resize applied to each view, and how views are stitched. The result is a core CameraRig of the
// *rendered* cameras (intrinsics after crop and scale), which the model uses unchanged.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/camera_rig.h"

namespace wrft::render {

class RigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RigSpec {
  CameraRig rig;          // rendered cameras, in stitch order
  bool stitched = false;  // views concatenated along width into one image
  int pad_top_px = 0;     // rows of black added above / below every view (nuScenes 360 -> 384)
  int pad_bottom_px = 0;
  std::string source;

  int StitchedWidth() const;
  int StitchedHeight() const;  // including padding
};

// A shipped rig by name (navsim, nuscenes, bev) or a YAML file. scale_override > 0 replaces the
// file's scale (e.g. 1/16 gives the tiny model's 64 x 256 NAVSIM view). Errors name the file and
// the field.
RigSpec LoadRig(const std::string& name_or_path, double scale_override = 0.0);
std::string RigsDir();

}  // namespace wrft::render
