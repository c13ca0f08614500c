#include "harness/train/average.h"

#include <torch/torch.h>

#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "harness/eval/rig_layout.h"
#include "harness/train/validation_rank.h"
#include "model/checkpoint.h"
#include "model/networks.h"

namespace wrft::train {

int RunAverage(const AverageOptions& options, std::ostream& out) {
  AverageOptions o = options;
  if (o.inputs.size() < 2)
    throw std::invalid_argument("wrft average: give at least two checkpoints to average");
  if (o.out_path.empty()) throw std::invalid_argument("wrft average: --out is required");
  nlohmann::json record = {{"inputs", o.inputs}};
  if (o.best > 0 || !o.validation_runs.empty()) {
    if (o.best < 1 || o.best > static_cast<int>(o.inputs.size())) {
      throw std::invalid_argument("wrft average: --best " + std::to_string(o.best) +
                                  " must lie in 1.." + std::to_string(o.inputs.size()) +
                                  " (the inputs) when --validation is given");
    }
    if (o.validation_runs.empty()) {
      throw std::invalid_argument(
          "wrft average --best: give --validation with one `wrft run` folder per checkpoint");
    }
    const std::vector<ValidationScore> ranked = RankByValidation(o.inputs, o.validation_runs);
    out << "validation ranking (" << ranked.size() << " runs, mean PDMS):\n";
    nlohmann::json ranking = nlohmann::json::array();
    o.inputs.clear();
    for (size_t k = 0; k < ranked.size(); ++k) {
      const bool chosen = static_cast<int>(k) < o.best;
      out << "  " << (chosen ? "* " : "  ") << std::fixed << std::setprecision(4)
          << ranked[k].pdms << "  EPDMS " << ranked[k].epdms << "  " << ranked[k].checkpoint
          << "  (" << ranked[k].run_dir << ")\n";
      ranking.push_back({{"checkpoint", ranked[k].checkpoint},
                         {"run", ranked[k].run_dir},
                         {"pdms", ranked[k].pdms},
                         {"epdms", ranked[k].epdms},
                         {"chosen", chosen}});
      if (chosen) o.inputs.push_back(ranked[k].checkpoint);
    }
    record = {{"inputs", o.inputs}, {"best", o.best}, {"ranking", ranking}};
  }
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
  const std::string record_path =
      std::filesystem::path(o.out_path).replace_extension("").string() + ".average.json";
  WriteFileAtomically(record_path, record.dump(1) + "\n");
  out << "wrote " << o.out_path << ": the mean of " << o.inputs.size() << " checkpoint"
      << (o.inputs.size() == 1 ? "" : "s") << " (" << record_path << ")\n";
  return 0;
}

}  // namespace wrft::train
