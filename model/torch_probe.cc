// LibTorch doctor check: forward, backward and gradient sanity on a seeded two-layer MLP.
#include "model/torch_probe.h"

#include <torch/torch.h>
#include <torch/version.h>

namespace wrft::model {

ProbeResult ProbeTorch() {
  ProbeResult r{"libtorch", false, ""};
  try {
    torch::manual_seed(0);
    torch::nn::Sequential net(torch::nn::Linear(8, 16), torch::nn::ReLU(),
                              torch::nn::Linear(16, 2));
    const torch::Tensor x = torch::randn({4, 8});       // [B, 8]
    const torch::Tensor target = torch::randn({4, 2});  // [B, 2]
    torch::Tensor loss = torch::mse_loss(net->forward(x), target);
    loss.backward();
    bool grads_ok = true;
    for (const auto& p : net->parameters()) {
      const torch::Tensor g = p.grad();
      grads_ok = grads_ok && g.defined() && torch::isfinite(g).all().item<bool>() &&
                 g.abs().sum().item<double>() > 0.0;
    }
    const double loss_value = loss.item<double>();
    r.ok = std::isfinite(loss_value) && grads_ok;
    r.detail = r.ok ? "MLP forward + backward on CPU, loss " + std::to_string(loss_value) + ", " +
                          std::to_string(torch::get_num_threads()) + " threads"
                    : "gradients missing or not finite";
  } catch (const std::exception& e) {
    r.detail = e.what();
  }
  return r;
}

std::string TorchVersion() { return TORCH_VERSION; }

}  // namespace wrft::model
