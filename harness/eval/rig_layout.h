// The model's view layout for a rendered rig: stitched rigs give one view holding every camera,
// the others one padded view per camera (what the renderer draws is what the model projects).
#pragma once

#include "model/camera_layout.h"
#include "model/config.h"
#include "render/rig.h"

namespace wrft::harness {

model::CameraLayout LayoutForRig(const render::RigSpec& rig);
// The layout of the rig a model config names (its rig and rig_scale), loaded.
model::CameraLayout LayoutForConfig(const model::WorldRftConfig& config);

}  // namespace wrft::harness
