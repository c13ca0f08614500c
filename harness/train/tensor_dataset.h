// A collected dataset held in memory as tensors, with batching for the trainers (includes torch:
// harness/train/ sources only).
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "harness/train/dataset.h"
#include "model/losses.h"
#include "model/networks.h"

namespace wrft::train {

struct TensorDataset {
  DatasetIndex index;
  torch::Tensor rgb;          // [S, V, H, W, 3] uint8
  torch::Tensor semantic_q;   // [S, V, H/4, W/4] uint8
  torch::Tensor log_depth_q;  // [S, V, H/4, W/4] float, NaN where no surface
  torch::Tensor ego_status;   // [S, 5] command one-hot, speed m/s, accel m/s^2
  torch::Tensor plan;         // [S, T, 3] ego frame
  torch::Tensor path;         // [S, N, 2] ego frame
  torch::Tensor path_mask;    // [S, N]
  torch::Tensor lead;         // [S, 4] the lead label (lead_label.h): present, gap m, speed m/s,
                              // speed known
  torch::Tensor next;         // [S] int64 global index of the next tick's sample, -1 at the end
  std::vector<int> scenario;  // [S] scenario index of each sample
  std::vector<int64_t> train_ids, val_ids;
  int64_t size() const { return static_cast<int64_t>(scenario.size()); }
};

// Reads every shard of the index (checksums checked against the index). Episodes whose scenario
// index % val_every == val_every - 1 form the validation split (0: none).
TensorDataset LoadTensorDataset(const std::string& dir, int val_every = 20);
// Several datasets of one shape and rig as one (DAgger's aggregate); the index is the first's.
TensorDataset LoadTensorDatasets(const std::vector<std::string>& dirs, int val_every = 20);

// Network inputs for samples `ids`: images [B, V, 3, H, W] float in [0, 1]; with previous_frame
// (a config with previous_frame_input) [B, V, 6, H, W] as model::ModelImages builds them from the
// previous tick's sample of the same episode.
model::PlanInputs BatchInputs(const TensorDataset& d, const torch::Tensor& ids,
                              bool previous_frame = false);
// Imitation targets for samples `ids` (semantic at 1/4 resolution, 255 = ignore; the lead label).
model::PlanTargets BatchTargets(const TensorDataset& d, const torch::Tensor& ids);
// The ids of the next tick's samples (the sample itself where the episode ends).
torch::Tensor NextIds(const TensorDataset& d, const torch::Tensor& ids);
// The ids of the previous tick's samples (the sample itself at an episode's first tick).
torch::Tensor PreviousIds(const TensorDataset& d, const torch::Tensor& ids);

// Checks the dataset's rig and resolution against a model config; throws naming both.
void CheckDatasetFitsConfig(const TensorDataset& d, const model::WorldRftConfig& config,
                            const std::string& dir);

}  // namespace wrft::train
