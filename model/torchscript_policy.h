// A user's planner exported from PyTorch as TorchScript, run in the loop (contract in
// docs/torchscript-policy.md): forward(images: float32[1, V, 3, H, W] RGB in [0, 1],
// ego_status: float32[1, 5] = (left, straight, right one-hot, speed m/s, accel m/s^2))
// -> float32[1, 8, 3] poses (x, y, yaw) in the ego frame at t = 0.5, 1.0, ..., 4.0 s.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/trajectory.h"
#include "model/worldrft_policy.h"

namespace wrft::model {

class TorchScriptPolicy {
 public:
  // Throws std::runtime_error naming the file when it cannot be loaded.
  static std::unique_ptr<TorchScriptPolicy> Load(const std::string& path, int num_threads = 0);
  ~TorchScriptPolicy();
  // views: V images of height x width x 3 uint8, rows top first. Throws std::runtime_error when
  // the output breaks the contract (shape or dtype), naming what was returned.
  Trajectory Plan(const std::vector<const uint8_t*>& views, int height, int width,
                  const EgoStatusInput& ego);

 private:
  struct Impl;
  explicit TorchScriptPolicy(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

}  // namespace wrft::model
