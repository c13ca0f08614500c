// WorldRFT checkpoints: parameters and buffers by name, the config YAML and a format version in
// one LibTorch archive. Loading into a different config, or a truncated / corrupt file, is a
// clear error naming the file.
#pragma once

#include <stdexcept>
#include <string>

#include "model/networks.h"

namespace wrft::model {

inline constexpr int64_t kCheckpointFormatVersion = 1;

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parameters, buffers and config; with an optimizer also its state and the training step, so a
// training run resumes exactly. Written to path.tmp, then renamed.
void SaveCheckpoint(const std::string& path, WorldRft& model,
                    torch::optim::Optimizer* optimizer = nullptr, int64_t step = 0);
// Restores an optimizer saved with SaveCheckpoint; returns the stored training step.
int64_t LoadOptimizerState(const std::string& path, torch::optim::Optimizer& optimizer);
// The config stored in a checkpoint.
WorldRftConfig ReadCheckpointConfig(const std::string& path);
// Loads into `model`, whose config must equal the checkpoint's except for training-only fields
// (loss weights, GRPO coefficients); architecture fields that differ are listed.
void LoadCheckpointInto(const std::string& path, WorldRft& model);
// As LoadCheckpointInto, but a checkpoint trained without previous_frame_input also loads into a
// model that has it (training's --init): every tensor is copied, the stem's weights for the
// (current - previous) channels start at zero, so the widened model plans exactly as the
// checkpoint did until training moves them.
void InitFromCheckpoint(const std::string& path, WorldRft& model);
// Builds the model from the checkpoint's own config and loads it.
WorldRft LoadCheckpoint(const std::string& path, const CameraLayout& layout);

}  // namespace wrft::model
