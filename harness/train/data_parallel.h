// Data parallelism over PyTorch's own c10d: a TCPStore (rank 0 serves it) and ProcessGroupGloo,
// the CPU backend Debian's LibTorch ships. Every rank holds the whole model; parameters are
// broadcast from rank 0 at the start, gradients are averaged in buckets after each backward, and
// any failed or timed-out collective (a rank died) throws one clear error instead of hanging.
// A world of size 1 communicates nothing.
#pragma once

#include <torch/torch.h>

#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "harness/train/distributed_options.h"

namespace wrft::train {

class DataParallel {
 public:
  explicit DataParallel(const ResolvedDistributed& where);
  ~DataParallel();
  int rank() const { return where_.rank; }
  int world_size() const { return where_.world_size; }
  bool is_root() const { return where_.rank == 0; }

  // Rank 0's parameters and buffers into every rank's module (at the start).
  void BroadcastModule(const torch::nn::Module& module);
  // `out` on rank 0; a stream that discards everything on the others (rank 0 alone logs).
  std::ostream& RootOnly(std::ostream& out);
  // Every tensor's grad averaged over the ranks, flattened into buckets of about bucket_bytes.
  void AverageGradients(const std::vector<torch::Tensor>& parameters, size_t bucket_bytes = 1 << 22);
  // Mean over the ranks, in place (every rank must pass the same keys).
  void Average(torch::Tensor& values);
  void Average(std::map<std::string, double>& values);
  // Seconds spent in gradient all-reduces so far (for the step breakdown).
  double allreduce_s() const { return allreduce_s_; }

 private:
  struct Impl;
  [[noreturn]] void Fail(const std::string& what, const std::exception& e) const;
  ResolvedDistributed where_;
  std::unique_ptr<Impl> impl_;
  std::ostream discard_{nullptr};
  double allreduce_s_ = 0.0;
};

}  // namespace wrft::train
