// WorldRFT cost on this machine, torch threads set explicitly (WRFT_BENCH_THREADS, default 2):
// parameters, inference ms per frame, training samples per second, resident memory.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <torch/csrc/autograd/profiler_legacy.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <unordered_map>

#include "core/heap_tuning.h"
#include "model/losses.h"
#include "model/networks.h"
#include "render/rig.h"

namespace {

using namespace wrft::model;

long RssKiB() {
  std::ifstream f("/proc/self/status");
  std::string k;
  long v = 0;
  while (f >> k) {
    if (k == "VmRSS:") {
      f >> v;
      break;
    }
  }
  return v;
}

// The allocator settings of the wrft executable (harness/cli/main.cc): big tensors stay in the
// process between steps instead of going back to the OS and faulting in again.
const bool kMallocTuned = [] {
  wrft::KeepFreedMemoryInProcess();
  return true;
}();

int Threads() {
  const char* env = std::getenv("WRFT_BENCH_THREADS");
  return env ? std::atoi(env) : 2;
}

PlanInputs Inputs(const CameraLayout& layout, int batch) {
  PlanInputs in;
  in.images =
      torch::rand({batch, layout.num_views, 3, layout.view_height_px, layout.view_width_px});
  in.ego_status = torch::zeros({batch, 5});
  in.ego_status.select(1, 3).fill_(8.0);
  return in;
}

// range(0): 0 tiny, 1 paper; range(1): batch; range(2): 1 the plan alone (kPlanOnly, what the
// policy and GRPO run), 0 every output (imitation's).
void BM_Inference(benchmark::State& state) {
  torch::set_num_threads(Threads());
  torch::manual_seed(0);
  const WorldRftConfig cfg = LoadConfig(state.range(0) == 0 ? "tiny" : "paper");
  const CameraLayout layout = StitchedLayout(wrft::render::LoadRig("navsim", cfg.rig_scale).rig);
  const long rss0 = RssKiB();
  WorldRft model(cfg, layout);
  model->eval();
  torch::NoGradGuard no_grad;
  const PlanInputs in = Inputs(layout, static_cast<int>(state.range(1)));
  const ForwardParts parts = state.range(2) ? kPlanOnly : ForwardParts{};
  model->forward(in, parts);  // warm-up
  for (auto _ : state) benchmark::DoNotOptimize(model->forward(in, parts).traj);
  state.SetItemsProcessed(state.iterations() * state.range(1));
  state.counters["params_M"] = CountParameters(*model, false) / 1e6;
  state.counters["rss_delta_MiB"] = (RssKiB() - rss0) / 1024.0;
  state.SetLabel(std::string(state.range(0) == 0 ? "tiny " : "paper ") +
                 std::to_string(layout.view_height_px) + "x" +
                 std::to_string(layout.view_width_px) + ", " + std::to_string(Threads()) +
                 " threads" + (state.range(2) ? ", plan only" : ", every output"));
}
BENCHMARK(BM_Inference)
    ->Args({0, 1, 1})
    ->Args({0, 1, 0})
    ->Args({0, 8, 1})
    ->Args({0, 8, 0})
    ->Args({1, 1, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// A model of `config` with random inputs and targets of batch B, and its optimizer.
struct TrainFixture {
  TrainFixture(const std::string& config, int batch)
      : cfg(LoadConfig(config)),
        layout(StitchedLayout(wrft::render::LoadRig("navsim", cfg.rig_scale).rig)),
        model(cfg, layout),
        B(batch),
        in(Inputs(layout, batch)),
        opt(model->parameters(), torch::optim::AdamWOptions(5e-5)) {
    model->FreezeGeometry();
    tg.traj = torch::rand({B, cfg.traj_points, 3});
    tg.path = torch::rand({B, cfg.path_points, 2});
    tg.path_mask = torch::ones({B, cfg.path_points});
    // L_sem is decoded at 1/4 resolution: so are its labels.
    tg.semantic = torch::randint(
        0, cfg.num_semantic_classes,
        {B, (layout.view_height_px + 3) / 4, (layout.view_width_px + 3) / 4}, torch::kLong);
    torch::NoGradGuard no_grad;
    tg.next_latent = model->EncodeLatent(in.images);
  }
  WorldRftConfig cfg;
  CameraLayout layout;
  WorldRft model;
  int B;
  PlanInputs in;
  PlanTargets tg;
  torch::optim::AdamW opt;
};

void BM_TrainStep(benchmark::State& state) {
  torch::set_num_threads(Threads());
  torch::manual_seed(0);
  TrainFixture f(state.range(0) == 0 ? "tiny" : "paper", static_cast<int>(state.range(1)));
  auto& [cfg, layout, model, B, in, tg, opt] = f;
  const long rss0 = RssKiB();
  for (auto _ : state) {
    opt.zero_grad();
    torch::Tensor loss = Losses(model->forward(in), tg, cfg).at("total");
    loss.backward();
    opt.step();
  }
  state.SetItemsProcessed(state.iterations() * B);
  state.counters["rss_delta_MiB"] = (RssKiB() - rss0) / 1024.0;
  state.counters["trainable_M"] = CountParameters(*model, true) / 1e6;
}
BENCHMARK(BM_TrainStep)->Args({0, 8})->Args({1, 2})->UseRealTime()->Unit(benchmark::kMillisecond);

// Where a training step's time goes: each iteration runs one step under LibTorch's (legacy CPU)
// profiler. Forward time per range of the model (model/networks.cc's ProfileRange: backbone,
// geometry and fusion, semantic head, latent attention, planner heads, refinement, world decoder);
// each backward op is charged to the range its forward op ran in (autograd's sequence numbers);
// the losses and the optimizer step are ranges of their own here. Counters: ms per step.
// The profiler's own overhead inflates the step (compare with BM_TrainStep).
void BM_TrainStepBreakdown(benchmark::State& state) {
  namespace prof = torch::autograd::profiler;
  torch::set_num_threads(Threads());
  torch::manual_seed(0);
  TrainFixture f("tiny", static_cast<int>(state.range(0)));
  auto& [cfg, layout, model, B, in, tg, opt] = f;
  auto step = [&] {
    opt.zero_grad();
    PlanOutputs out;
    torch::Tensor loss;
    {
      RECORD_USER_SCOPE("wrft::forward");
      out = model->forward(in);
    }
    {
      RECORD_USER_SCOPE("wrft::losses");
      loss = Losses(out, tg, cfg).at("total");
    }
    {
      RECORD_USER_SCOPE("wrft::backward");
      loss.backward();
    }
    {
      RECORD_USER_SCOPE("wrft::optimizer");
      opt.step();
    }
  };
  step();  // warm-up
  std::map<std::string, double> forward_us, backward_us;
  for (auto _ : state) {
    prof::enableProfilerLegacy(prof::ProfilerConfig(prof::ProfilerState::CPU));
    step();
    const prof::thread_event_lists lists = prof::disableProfilerLegacy();
    // Pass 1: ranges and the innermost wrft:: range of every forward op (by sequence number).
    std::unordered_map<int64_t, std::string> range_of_sequence;
    for (const auto& events : lists) {
      std::vector<const prof::LegacyEvent*> open;  // push events
      std::vector<std::string> ranges;             // open wrft:: ranges, innermost last
      for (const prof::LegacyEvent& e : events) {
        if (e.kind() == prof::EventKind::PushRange) {
          open.push_back(&e);
          const std::string name = e.name();
          if (name.rfind("wrft::", 0) == 0) ranges.push_back(name.substr(6));
          if (e.sequenceNr() >= 0 && !ranges.empty() && name.rfind("autograd::", 0) != 0)
            range_of_sequence.emplace(e.sequenceNr(), ranges.back());
        } else if (e.kind() == prof::EventKind::PopRange && !open.empty()) {
          const prof::LegacyEvent& push = *open.back();
          open.pop_back();
          const std::string name = push.name();
          if (name.rfind("wrft::", 0) == 0) {
            ranges.pop_back();
            const std::string range = name.substr(6);
            if (range == "forward" || range == "backward" || range == "losses" ||
                range == "optimizer") {
              forward_us["total_" + range] += push.cpuElapsedUs(e);
            } else {
              forward_us[range] += push.cpuElapsedUs(e);
            }
          }
        }
      }
    }
    // Pass 2: backward nodes (ranges named like "ConvolutionBackward0", carrying their forward
    // op's sequence number), outermost only, charged to that op's range.
    for (const auto& events : lists) {
      std::vector<std::pair<const prof::LegacyEvent*, bool>> open;  // push, is a backward node
      int nodes_open = 0;
      for (const prof::LegacyEvent& e : events) {
        if (e.kind() == prof::EventKind::PushRange) {
          const std::string name = e.name();
          const bool node = name.find("Backward") != std::string::npos &&
                            name.rfind("autograd::", 0) != 0 && e.sequenceNr() >= 0;
          open.push_back({&e, node});
          nodes_open += node;
        } else if (e.kind() == prof::EventKind::PopRange && !open.empty()) {
          const auto [push, node] = open.back();
          open.pop_back();
          if (!node) continue;
          --nodes_open;
          if (nodes_open > 0) continue;  // inside another node: counted there
          const auto it = range_of_sequence.find(push->sequenceNr());
          backward_us[it == range_of_sequence.end() ? "unranged" : it->second] +=
              push->cpuElapsedUs(e);
        }
      }
    }
  }
  const double n = static_cast<double>(state.iterations());
  for (const auto& [k, v] : forward_us) state.counters["fwd_" + k + "_ms"] = v / n / 1000.0;
  for (const auto& [k, v] : backward_us) state.counters["bwd_" + k + "_ms"] = v / n / 1000.0;
  state.SetItemsProcessed(state.iterations() * B);
}
BENCHMARK(BM_TrainStepBreakdown)->Arg(8)->Iterations(5)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
