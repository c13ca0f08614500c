#include "model/torchscript_policy.h"

#include "core/policy_contract_error.h"

#include <torch/script.h>
#include <torch/torch.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace wrft::model {

struct TorchScriptPolicy::Impl {
  torch::jit::Module module;
  std::string path;
};

TorchScriptPolicy::TorchScriptPolicy(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TorchScriptPolicy::~TorchScriptPolicy() = default;

std::unique_ptr<TorchScriptPolicy> TorchScriptPolicy::Load(const std::string& path,
                                                           int num_threads) {
  if (num_threads > 0) torch::set_num_threads(num_threads);
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error(path + (std::filesystem::exists(path)
                                         ? ": not a regular file (a folder, FIFO or device)"
                                         : ": TorchScript file does not exist"));
  }
  try {
    impl->module = torch::jit::load(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("torchscript policy '" + path +
                             "': cannot load: " + e.what_without_backtrace());
  }
  impl->module.eval();
  return std::unique_ptr<TorchScriptPolicy>(new TorchScriptPolicy(std::move(impl)));
}

Trajectory TorchScriptPolicy::Plan(const std::vector<const uint8_t*>& views, int height, int width,
                                   const EgoStatusInput& ego) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> images;
  for (const uint8_t* rgb : views) {
    images.push_back(torch::from_blob(const_cast<uint8_t*>(rgb), {height, width, 3}, torch::kUInt8)
                         .permute({2, 0, 1})
                         .to(torch::kFloat) /
                     255.0);
  }
  torch::Tensor status = torch::zeros({1, 5});
  status[0][ego.command == DrivingCommand::kLeft    ? 0
            : ego.command == DrivingCommand::kRight ? 2
                                                    : 1] = 1.0;
  status[0][3] = ego.speed_mps;
  status[0][4] = ego.accel_mps2;
  torch::Tensor out;
  const std::string contract =
      " (docs/torchscript-policy.md: forward(images [1, V, 3, H, W], ego_status [1, 5]) -> "
      "[1, 8, 3])";
  try {
    out = impl_->module.forward({torch::stack(images).unsqueeze(0), status}).toTensor();
  } catch (const c10::Error& e) {
    // LibTorch's own errors carry a C++ backtrace: the user needs the message.
    throw PolicyContractError("torchscript policy '" + impl_->path + "': forward failed: " +
                              e.what_without_backtrace() + contract);
  } catch (const std::exception& e) {
    // TorchScript's own exceptions carry the script's traceback, which the user wants.
    throw PolicyContractError("torchscript policy '" + impl_->path + "': forward failed: " +
                              e.what() + contract);
  }
  if (out.dim() != 3 || out.size(0) != 1 || out.size(2) != 3 || out.size(1) < 2) {
    std::ostringstream shape;
    shape << out.sizes();
    throw PolicyContractError("torchscript policy '" + impl_->path + "': returned shape " +
                              shape.str() + ", expected [1, 8, 3] (x, y, yaw per 0.5 s)");
  }
  const torch::Tensor poses = out[0].to(torch::kDouble).contiguous();
  std::vector<TrajectoryPoint> pts;
  for (int i = 0; i < poses.size(0); ++i) {
    pts.push_back({0.5 * (i + 1), poses[i][0].item<double>(), poses[i][1].item<double>(),
                   poses[i][2].item<double>()});
  }
  return Trajectory(std::move(pts));
}

}  // namespace wrft::model
