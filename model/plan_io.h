// Between raw planning inputs (uint8 views, ego status) and the network's tensors, shared by the
// inference policy and the trainers (includes torch: model/ and harness/train/ only).
#pragma once

#include <cstdint>
#include <vector>

#include "model/networks.h"
#include "model/worldrft_policy.h"

namespace wrft::model {

// views: one [H, W, 3] uint8 image per layout view -> PlanInputs with batch 1.
PlanInputs MakePlanInputs(const CameraLayout& layout, const std::vector<const uint8_t*>& views,
                          const EgoStatusInput& ego);
// The b-th plan of a batch of outputs, in core types.
WorldRftPlan PlanFromOutputs(const PlanOutputs& out, const WorldRftConfig& config, int64_t b = 0);
// [B, 5] ego status rows: command one-hot, speed m/s, acceleration m/s^2.
torch::Tensor EgoStatusTensor(const std::vector<EgoStatusInput>& ego);

}  // namespace wrft::model
