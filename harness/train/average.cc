#include "harness/train/average.h"

#include <torch/torch.h>

#include <ostream>
#include <stdexcept>

#include "harness/eval/rig_layout.h"
#include "model/checkpoint.h"
#include "model/networks.h"

namespace wrft::train {

int RunAverage(const AverageOptions& o, std::ostream& out) {
  if (o.inputs.size() < 2)
    throw std::invalid_argument("wrft average: give at least two checkpoints to average");
  if (o.out_path.empty()) throw std::invalid_argument("wrft average: --out is required");
  const model::WorldRftConfig cfg = model::ReadCheckpointConfig(o.inputs[0]);
  const model::CameraLayout layout = harness::LayoutForConfig(cfg);
  model::WorldRft sum(cfg, layout);
  model::LoadCheckpointInto(o.inputs[0], sum);
  torch::NoGradGuard no_grad;
  for (size_t k = 1; k < o.inputs.size(); ++k) {
    model::WorldRft next(cfg, layout);  // the first's architecture: another is refused by name
    model::LoadCheckpointInto(o.inputs[k], next);
    auto next_params = next->named_parameters();
    for (auto& p : sum->named_parameters()) p.value().add_(next_params[p.key()]);
    auto next_buffers = next->named_buffers();
    for (auto& b : sum->named_buffers()) {
      if (b.value().is_floating_point()) b.value().add_(next_buffers[b.key()]);
    }
  }
  const double n = static_cast<double>(o.inputs.size());
  for (auto& p : sum->named_parameters()) p.value().div_(n);
  for (auto& b : sum->named_buffers()) {
    if (b.value().is_floating_point()) b.value().div_(n);
  }
  model::SaveCheckpoint(o.out_path, sum);
  out << "wrote " << o.out_path << ": the mean of " << o.inputs.size() << " checkpoints\n";
  return 0;
}

}  // namespace wrft::train
