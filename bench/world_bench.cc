// SUMO world throughput: steps per second with about 20, 100 and 300 vehicles on the grid town,
// and the cost of a fork (save, 50 steps, restore) as the vehicle count grows.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "harness/sim/agent_futures.h"
#include "harness/sim/sumo_gui_viewer.h"
#include "harness/sim/world.h"
#include "scenarios/scenario_loader.h"

namespace {

// A 10 x 10 grid, 150 m blocks, two lanes per direction, built once with netgenerate: room for
// several hundred vehicles.
std::string BenchNetwork() {
  static const std::string path = [] {
    const std::string p = "/tmp/wrft_bench_grid10.net.xml";
    const std::string cmd =
        "netgenerate --grid --grid.number 10 --grid.length 150 -L 2 "
        "--no-turnarounds true --no-warnings true -o " +
        p + " > /dev/null";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("netgenerate failed: " + cmd);
    return p;
  }();
  return path;
}

wrft::scenarios::ScenarioSpec GridScenario(double vehicles_per_hour_per_flow) {
  wrft::scenarios::ScenarioSpec s;
  s.name = "bench";
  s.source = "world_bench";
  s.network_path = BenchNetwork();
  s.warmup_s = 200.0;
  s.duration_s = 3600.0;
  const std::string letters = "ABCDEFGHIJ";
  for (int i = 0; i < 10; ++i) {
    const std::string n = std::to_string(i);
    s.flows.push_back({"A" + n + "B" + n, "I" + n + "J" + n, vehicles_per_hour_per_flow, 0.0, 1e6,
                       "car", "best", "max"});
    s.flows.push_back({"J" + n + "I" + n, "B" + n + "A" + n, vehicles_per_hour_per_flow, 0.0, 1e6,
                       "car", "best", "max"});
  }
  s.ego.route_edges = {"A0B0", "B0C0"};
  s.ego.start_position_m = 20.0;
  return s;
}

// Arg: vehicles per hour per flow (20 flows); the counter says how many vehicles were present.
void BM_WorldStep(benchmark::State& state) {
  auto world = wrft::harness::World::Open(GridScenario(static_cast<double>(state.range(0))), 1);
  const wrft::Pose2 X = world->Snapshot().ego.X_W_rear_axle;
  for (auto _ : state) {
    world->ApplyEgo(X, 0.0);
    world->Step();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["vehicles"] = static_cast<double>(world->Snapshot().agents.size());
}
BENCHMARK(BM_WorldStep)->Arg(35)->Arg(170)->Arg(520)->Unit(benchmark::kMicrosecond);

void BM_WorldStepWithSnapshot(benchmark::State& state) {
  auto world = wrft::harness::World::Open(GridScenario(static_cast<double>(state.range(0))), 1);
  for (auto _ : state) {
    world->Step();
    benchmark::DoNotOptimize(world->Snapshot());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["vehicles"] = static_cast<double>(world->Snapshot().agents.size());
}
BENCHMARK(BM_WorldStepWithSnapshot)->Arg(35)->Arg(170)->Arg(520)->Unit(benchmark::kMicrosecond);

// The same over libtraci (a `sumo` process, what --sumo-gui's viewer uses, without the window):
// every query is a TraCI round trip, so the snapshot's per-vehicle queries dominate.
void BM_RemoteWorldStepWithSnapshot(benchmark::State& state) {
  wrft::harness::WorldOptions options;
  options.sumo_binary = "sumo";
  auto world =
      wrft::harness::World::Open(GridScenario(static_cast<double>(state.range(0))), 1, options);
  for (auto _ : state) {
    world->Step();
    benchmark::DoNotOptimize(world->Snapshot());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["vehicles"] = static_cast<double>(world->Snapshot().agents.size());
}
BENCHMARK(BM_RemoteWorldStepWithSnapshot)
    ->Arg(35)
    ->Arg(170)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();  // the time is spent in the sumo process

// What the sumo-gui viewer costs per step (ego placed, stepped, drawn), over headless sumo.
void BM_ViewerCatchUpStep(benchmark::State& state) {
  wrft::harness::WorldOptions options;
  options.ego_in_sumo = false;
  const wrft::scenarios::ScenarioSpec s = GridScenario(static_cast<double>(state.range(0)));
  auto world = wrft::harness::World::Open(s, 1, options);
  wrft::harness::SumoGuiOptions gui;
  gui.binary = "sumo";
  gui.delay_ms = 0;  // the cost, not the pacing
  auto viewer = wrft::harness::SumoGuiViewer::Open(s, 1, options, gui);
  for (auto _ : state) {
    world->Step();
    viewer->CatchUp(*world);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["vehicles"] = static_cast<double>(world->Snapshot().agents.size());
}
BENCHMARK(BM_ViewerCatchUpStep)->Arg(35)->Arg(170)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_Fork50Steps(benchmark::State& state) {
  auto world = wrft::harness::World::Open(GridScenario(static_cast<double>(state.range(0))), 1);
  const wrft::Pose2 X = world->Snapshot().ego.X_W_rear_axle;
  for (auto _ : state) {
    benchmark::DoNotOptimize(wrft::harness::ReactiveFutures(
        *world, [&](double) { return X; }, [](double) { return 0.0; }, 50,
        state.range(1) ? wrft::harness::ForkMethod::kProcess : wrft::harness::ForkMethod::kReplay));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["vehicles"] = static_cast<double>(world->Snapshot().agents.size());
}
// Second arg: 0 = save / replay / restore, 1 = child process. Wall time (the child's steps count).
BENCHMARK(BM_Fork50Steps)
    ->ArgsProduct({{35, 170, 520}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
