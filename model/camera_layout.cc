#include "model/camera_layout.h"

#include <algorithm>
#include <stdexcept>

namespace wrft::model {

CameraLayout StitchedLayout(const CameraRig& rig) {
  CameraLayout l;
  l.rig = rig;
  l.num_views = 1;
  int x = 0;
  for (const Camera& c : rig.cameras) {
    if (l.view_height_px != 0 && c.height_px != l.view_height_px) {
      throw std::invalid_argument("StitchedLayout: camera '" + c.name + "' has height " +
                                  std::to_string(c.height_px) + ", the others " +
                                  std::to_string(l.view_height_px));
    }
    l.view_height_px = c.height_px;
    l.view_of_camera.push_back(0);
    l.x0_px.push_back(x);
    l.y0_px.push_back(0);
    x += c.width_px;
  }
  l.view_width_px = x;
  return l;
}

CameraLayout SeparateLayout(const CameraRig& rig, int pad_top_px, int pad_bottom_px) {
  CameraLayout l;
  l.rig = rig;
  l.num_views = static_cast<int>(rig.cameras.size());
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    l.view_of_camera.push_back(static_cast<int>(i));
    l.x0_px.push_back(0);
    l.y0_px.push_back(pad_top_px);
    l.view_width_px = std::max(l.view_width_px, rig.cameras[i].width_px);
    l.view_height_px =
        std::max(l.view_height_px, rig.cameras[i].height_px + pad_top_px + pad_bottom_px);
  }
  return l;
}

}  // namespace wrft::model
