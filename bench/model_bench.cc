// WorldRFT cost on this machine, torch threads set explicitly (WRFT_BENCH_THREADS, default 2):
// parameters, inference ms per frame, training samples per second, resident memory.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cstdlib>
#include <fstream>
#include <string>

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

// range(0): 0 tiny, 1 paper; range(1): batch.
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
  model->forward(in);  // warm-up
  for (auto _ : state) benchmark::DoNotOptimize(model->forward(in).traj);
  state.SetItemsProcessed(state.iterations() * state.range(1));
  state.counters["params_M"] = CountParameters(*model, false) / 1e6;
  state.counters["rss_delta_MiB"] = (RssKiB() - rss0) / 1024.0;
  state.SetLabel(std::string(state.range(0) == 0 ? "tiny " : "paper ") +
                 std::to_string(layout.view_height_px) + "x" +
                 std::to_string(layout.view_width_px) + ", " + std::to_string(Threads()) +
                 " threads");
}
BENCHMARK(BM_Inference)
    ->Args({0, 1})
    ->Args({0, 8})
    ->Args({1, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_TrainStep(benchmark::State& state) {
  torch::set_num_threads(Threads());
  torch::manual_seed(0);
  const WorldRftConfig cfg = LoadConfig(state.range(0) == 0 ? "tiny" : "paper");
  const CameraLayout layout = StitchedLayout(wrft::render::LoadRig("navsim", cfg.rig_scale).rig);
  WorldRft model(cfg, layout);
  model->FreezeGeometry();
  const int B = static_cast<int>(state.range(1));
  const PlanInputs in = Inputs(layout, B);
  PlanTargets tg;
  tg.traj = torch::rand({B, cfg.traj_points, 3});
  tg.path = torch::rand({B, cfg.path_points, 2});
  tg.path_mask = torch::ones({B, cfg.path_points});
  tg.semantic = torch::randint(0, cfg.num_semantic_classes,
                               {B, layout.view_height_px, layout.view_width_px}, torch::kLong);
  {
    torch::NoGradGuard no_grad;
    tg.next_latent = model->EncodeLatent(in.images);
  }
  torch::optim::AdamW opt(model->parameters(), torch::optim::AdamWOptions(5e-5));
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

}  // namespace
