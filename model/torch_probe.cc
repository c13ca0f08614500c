// LibTorch doctor check: forward, backward and gradient sanity on a seeded two-layer MLP.
#include "model/torch_probe.h"

#include <torch/torch.h>
#include <torch/version.h>

#include <dlfcn.h>

#include <filesystem>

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

std::string BlasLibraryPath() {
  void* sgemm = dlsym(RTLD_DEFAULT, "sgemm_");
  Dl_info info{};
  if (!sgemm || !dladdr(sgemm, &info) || !info.dli_fname) return "";
  std::error_code ec;
  const std::filesystem::path real = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::string(info.dli_fname) : real.string();
}

ProbeResult ProbeBlas() {
  ProbeResult r{"blas", false, ""};
  const std::string path = BlasLibraryPath();
  if (path.empty()) {
    r.detail = "no sgemm_ in the process: LibTorch's BLAS is not loaded";
    return r;
  }
  for (const char* fast : {"openblas", "mkl", "blis"}) {
    if (path.find(fast) != std::string::npos) {
      r.ok = true;
      r.detail = "LibTorch's matrix products run in " + path;
      return r;
    }
  }
  r.detail = "LibTorch's matrix products run in " + path +
             " (the reference BLAS: WorldRFT inference about 5x slower); install "
             "libopenblas0-openmp (scripts/install-deps.sh) or point the libblas.so.3 "
             "alternative at an optimised BLAS";
  return r;
}

}  // namespace wrft::model
