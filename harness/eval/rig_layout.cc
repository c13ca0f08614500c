#include "harness/eval/rig_layout.h"

namespace wrft::harness {

model::CameraLayout LayoutForRig(const render::RigSpec& rig) {
  return rig.stitched ? model::StitchedLayout(rig.rig)
                      : model::SeparateLayout(rig.rig, rig.pad_top_px, rig.pad_bottom_px);
}

model::CameraLayout LayoutForConfig(const model::WorldRftConfig& config) {
  return LayoutForRig(render::LoadRig(config.rig, config.rig_scale));
}

}  // namespace wrft::harness
