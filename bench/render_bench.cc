// Renderer throughput on the grid town with 60 agents: stitched NAVSIM view at 256 x 1024 and
// at the tiny model's 64 x 256, RGB only and with depth + semantics; plus the cost of the
// dynamic-geometry upload alone and of building the meshes on the CPU.
#include <benchmark/benchmark.h>

#include <random>

#include "core/heap_tuning.h"
#include "harness/sim/world.h"
#include "render/renderer.h"
#include "scenarios/scenario_loader.h"

namespace {

// The allocator settings of the wrft executable (harness/cli/main.cc), so frames are timed as
// `wrft collect` makes them.
const bool kMallocTuned = [] {
  wrft::KeepFreedMemoryInProcess();
  return true;
}();

struct Fixture {
  wrft::Map map;
  std::vector<wrft::AgentBox> agents;
  wrft::Pose2 X_W_ego;
};

const Fixture& GridTown() {
  static const Fixture f = [] {
    Fixture out;
    const auto s = wrft::scenarios::LoadSuite("navmini").scenarios;
    for (const auto& sc : s) {
      if (sc.family != "right_turn_pedestrians") continue;
      auto world = wrft::harness::World::Open(sc, sc.seed);
      out.map = world->map();
      out.X_W_ego = world->Snapshot().ego.X_W_rear_axle;
      break;
    }
    out.map.IndexLanes();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-40.0, 40.0);
    for (int i = 0; i < 60; ++i) {
      wrft::AgentBox a;
      a.id = "a" + std::to_string(i);
      a.cls = i % 5 == 0 ? wrft::AgentClass::kPedestrian : wrft::AgentClass::kCar;
      a.X_W_center = {out.X_W_ego.x + u(rng), out.X_W_ego.y + u(rng), u(rng) / 10.0};
      out.agents.push_back(a);
    }
    return out;
  }();
  return f;
}

wrft::render::Renderer& SharedRenderer() {
  static std::unique_ptr<wrft::render::Renderer> r = [] {
    auto renderer = wrft::render::MakeRenderer();
    renderer->SetStaticScene(wrft::render::BuildStaticMesh(GridTown().map, {}));
    return renderer;
  }();
  return *r;
}

// range(0): 16 = 256 x 1024, 4 = 64 x 256 (scale 1/range(0) of the raw views); range(1): extras.
void BM_RenderNavsim(benchmark::State& state) {
  const Fixture& f = GridTown();
  wrft::render::Renderer& renderer = SharedRenderer();
  const auto rig = wrft::render::LoadRig("navsim", state.range(0) == 16 ? 0.25 : 0.0625);
  const auto dynamic = wrft::render::BuildDynamicMesh(f.agents, {}, f.map);
  wrft::render::RenderOptions options;
  options.depth = options.semantic = state.range(1) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render(dynamic, f.X_W_ego, rig, options));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::to_string(rig.StitchedHeight()) + "x" + std::to_string(rig.StitchedWidth()) +
                 (options.depth ? " rgb+depth+semantic" : " rgb"));
}
// Wall time: llvmpipe rasterises on worker threads, so CPU time of this thread undercounts.
BENCHMARK(BM_RenderNavsim)
    ->Args({16, 0})
    ->Args({16, 1})
    ->Args({4, 0})
    ->Args({4, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_BuildDynamicMesh(benchmark::State& state) {
  const Fixture& f = GridTown();
  for (auto _ : state)
    benchmark::DoNotOptimize(wrft::render::BuildDynamicMesh(f.agents, {}, f.map));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BuildDynamicMesh)->Unit(benchmark::kMicrosecond);

void BM_BuildStaticMesh(benchmark::State& state) {
  const Fixture& f = GridTown();
  size_t vertices = 0;
  for (auto _ : state) vertices = wrft::render::BuildStaticMesh(f.map, {}).vertices.size();
  state.counters["static_vertices"] = static_cast<double>(vertices);
  state.counters["static_MiB"] = vertices * sizeof(wrft::render::Vertex) / 1048576.0;
}
BENCHMARK(BM_BuildStaticMesh)->Unit(benchmark::kMillisecond);

}  // namespace
