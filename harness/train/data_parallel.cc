// c10d process group set-up, bucketed gradient averaging, clear errors.
#include "harness/train/data_parallel.h"

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace wrft::train {

namespace {

int EnvInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (*end != '\0' || n < 0 || n > 1 << 20)
    throw std::invalid_argument(std::string(name) + "='" + v + "': expected a non-negative integer");
  return static_cast<int>(n);
}

uint16_t ParsePort(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const long port = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || port < 1 || port > 65535)
    throw std::invalid_argument(what + ": port '" + text + "' is not 1 .. 65535");
  return static_cast<uint16_t>(port);
}

}  // namespace

ResolvedDistributed ResolveDistributed(const DistributedOptions& f) {
  ResolvedDistributed r;
  r.world_size = f.world_size >= 0 ? f.world_size : EnvInt("WORLD_SIZE", 1);
  r.rank = f.rank >= 0 ? f.rank : EnvInt("RANK", 0);
  if (r.world_size < 1) throw std::invalid_argument("--world-size / WORLD_SIZE must be >= 1");
  if (r.rank >= r.world_size) {
    throw std::invalid_argument("--rank / RANK " + std::to_string(r.rank) + " is not in 0 .. " +
                                std::to_string(r.world_size - 1) + " (WORLD_SIZE " +
                                std::to_string(r.world_size) + ")");
  }
  if (!f.master.empty()) {
    const size_t colon = f.master.rfind(':');
    if (colon == std::string::npos || colon == 0)
      throw std::invalid_argument("--master '" + f.master + "': expected ADDR:PORT");
    r.master_addr = f.master.substr(0, colon);
    r.master_port = ParsePort(f.master.substr(colon + 1), "--master");
  } else {
    if (const char* a = std::getenv("MASTER_ADDR"); a && *a) r.master_addr = a;
    if (const char* p = std::getenv("MASTER_PORT"); p && *p) r.master_port = ParsePort(p, "MASTER_PORT");
  }
  if (!(f.timeout_s > 0.0)) throw std::invalid_argument("--dist-timeout must be > 0 s");
  r.timeout_s = f.timeout_s;
  return r;
}

struct DataParallel::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

DataParallel::DataParallel(const ResolvedDistributed& where) : where_(where) {
  if (where_.world_size == 1) return;
  impl_ = std::make_unique<Impl>();
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(where_.timeout_s * 1000));
  try {
    c10d::TCPStoreOptions store_options;
    store_options.port = where_.master_port;
    store_options.isServer = where_.rank == 0;
    store_options.numWorkers = where_.world_size;
    store_options.waitWorkers = true;
    store_options.timeout = timeout;
    impl_->store = c10::make_intrusive<c10d::TCPStore>(where_.master_addr, store_options);
    auto options = c10d::ProcessGroupGloo::Options::create();
    options->timeout = timeout;
    options->devices.push_back(
        c10d::ProcessGroupGloo::createDeviceForHostname(where_.master_addr == "localhost"
                                                            ? std::string("127.0.0.1")
                                                            : where_.master_addr));
    impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, where_.rank,
                                                               where_.world_size, options);
  } catch (const std::exception& e) {
    Fail("joining the process group at " + where_.master_addr + ":" +
             std::to_string(where_.master_port),
         e);
  }
}

DataParallel::~DataParallel() = default;

void DataParallel::Fail(const std::string& what, const std::exception& e) const {
  std::string message = e.what();
  if (const auto* c = dynamic_cast<const c10::Error*>(&e)) message = c->what_without_backtrace();
  throw std::runtime_error("data-parallel rank " + std::to_string(where_.rank) + " of " +
                           std::to_string(where_.world_size) + ": " + what +
                           " failed (a rank died, or none answered within " +
                           std::to_string(static_cast<int>(where_.timeout_s)) + " s): " + message);
}

std::ostream& DataParallel::RootOnly(std::ostream& out) { return is_root() ? out : discard_; }

void DataParallel::BroadcastModule(const torch::nn::Module& module) {
  if (!impl_) return;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> tensors = module.parameters();
  for (const torch::Tensor& b : module.buffers()) tensors.push_back(b);
  try {
    for (const torch::Tensor& t : tensors) {
      std::vector<at::Tensor> one{t.detach()};
      impl_->group->broadcast(one)->wait();
    }
  } catch (const std::exception& e) {
    Fail("broadcast", e);
  }
}

void DataParallel::AverageGradients(const std::vector<torch::Tensor>& parameters, size_t bucket_bytes) {
  if (!impl_) return;
  const auto t0 = std::chrono::steady_clock::now();
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> grads;
  for (const torch::Tensor& p : parameters) {
    if (!p.requires_grad()) continue;
    if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);
    grads.push_back(p.grad());
  }
  try {
    size_t begin = 0;
    while (begin < grads.size()) {
      size_t end = begin, bytes = 0;
      while (end < grads.size() && (end == begin || bytes + grads[end].nbytes() <= bucket_bytes)) {
        bytes += grads[end].nbytes();
        ++end;
      }
      std::vector<torch::Tensor> bucket(grads.begin() + begin, grads.begin() + end);
      std::vector<at::Tensor> flat{torch::cat([&] {
        std::vector<torch::Tensor> views;
        for (const auto& g : bucket) views.push_back(g.reshape(-1));
        return views;
      }())};
      impl_->group->allreduce(flat)->wait();
      flat[0].div_(where_.world_size);
      int64_t offset = 0;
      for (auto& g : bucket) {
        g.copy_(flat[0].narrow(0, offset, g.numel()).view_as(g));
        offset += g.numel();
      }
      begin = end;
    }
  } catch (const std::exception& e) {
    Fail("gradient all-reduce", e);
  }
  allreduce_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void DataParallel::Average(torch::Tensor& values) {
  if (!impl_) return;
  try {
    std::vector<at::Tensor> one{values};
    impl_->group->allreduce(one)->wait();
    values.div_(where_.world_size);
  } catch (const std::exception& e) {
    Fail("all-reduce", e);
  }
}

void DataParallel::Average(std::map<std::string, double>& values) {
  if (!impl_) return;
  std::vector<double> flat;
  for (const auto& [key, value] : values) flat.push_back(value);
  torch::Tensor t = torch::tensor(flat, torch::kDouble);
  Average(t);
  size_t i = 0;
  for (auto& [key, value] : values) value = t[static_cast<int64_t>(i++)].item<double>();
}

}  // namespace wrft::train
