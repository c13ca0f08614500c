// Scoring throughput: PDMS proposals per second and PDM-Closed plans per second on one core, and
// how they scale with agents and map size. Items/s in the output is the figure to read.
#include <benchmark/benchmark.h>

#include "bench/synthetic_scene.h"
#include "scoring/map_polygons.h"
#include "scoring/pdm_closed.h"
#include "scoring/pdm_scorer.h"

namespace {

using wrft::bench::SyntheticPlans;
using wrft::bench::SyntheticScene;

void BM_ScorePlans(benchmark::State& state) {
  const auto scene =
      SyntheticScene(static_cast<int>(state.range(1)), static_cast<int>(state.range(0)), 1);
  const wrft::scoring::PdmScorer scorer(scene);
  const auto reference = wrft::scoring::PlanPdmClosed(scorer).reference;
  const auto plans = SyntheticPlans(64, 2);
  for (auto _ : state) benchmark::DoNotOptimize(scorer.ScorePlans(reference, plans));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(plans.size()));
  state.counters["agents"] = static_cast<double>(state.range(0));
  state.counters["lanes"] = static_cast<double>(scene.map.lanes.size());
}
// Headline: 50 agents, 200 lanes; then the scaling grid.
BENCHMARK(BM_ScorePlans)
    ->ArgsProduct({{10, 50, 200}, {50, 200, 1000}})
    ->Unit(benchmark::kMicrosecond);

// PDMS alone against PDMS with NAVSIM v2.2's EPDMS beside it (arg 2: 0 off, 1 on), same scene
// and plans, 50 agents and 200 lanes; the scene carries an ego history so HC does real work.
void BM_ScorePlansEpdms(benchmark::State& state) {
  auto scene = SyntheticScene(200, 50, 1);
  for (int f = 0; f < 4; ++f) {
    wrft::EgoState e = scene.ego;
    e.time_s = -1.5 + 0.5 * f;
    e.X_W_rear_axle = scene.ego.X_W_rear_axle * wrft::Pose2{10.0 * e.time_s, 0.0, 0.0};
    scene.ego_history.push_back(e);
  }
  wrft::scoring::ScorerConfig config;
  config.epdms = state.range(0) != 0;
  const wrft::scoring::PdmScorer scorer(scene, config);
  const auto reference = wrft::scoring::PlanPdmClosed(scorer);
  const auto plans = SyntheticPlans(64, 2);
  for (auto _ : state) {
    benchmark::DoNotOptimize(scorer.ScorePlans(reference.reference, plans, &reference.reference_v2));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(plans.size()));
  state.counters["epdms"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_ScorePlansEpdms)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_PdmClosed(benchmark::State& state) {
  const auto scene =
      SyntheticScene(static_cast<int>(state.range(1)), static_cast<int>(state.range(0)), 1);
  const wrft::scoring::PdmScorer scorer(scene);
  for (auto _ : state) benchmark::DoNotOptimize(wrft::scoring::PlanPdmClosed(scorer));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PdmClosed)
    ->Args({50, 200})
    ->Args({10, 50})
    ->Args({200, 1000})
    ->Unit(benchmark::kMillisecond);

void BM_PrepareScorer(benchmark::State& state) {
  const auto scene =
      SyntheticScene(static_cast<int>(state.range(1)), static_cast<int>(state.range(0)), 1);
  for (auto _ : state) {
    const wrft::scoring::PdmScorer scorer(scene);
    benchmark::DoNotOptimize(&scorer);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PrepareScorer)->Args({50, 200})->Unit(benchmark::kMicrosecond);

// Closing the drivable layer's seams, done once per network when a SUMO map is extracted: the
// synthetic chain's road segments (one per 5 lanes). Items/s: maps per second.
void BM_CloseDrivableSeams(benchmark::State& state) {
  const auto scene = SyntheticScene(static_cast<int>(state.range(0)), 0, 1);
  for (auto _ : state) {
    state.PauseTiming();
    wrft::Map map = scene.map;
    state.ResumeTiming();
    benchmark::DoNotOptimize(wrft::scoring::CloseDrivableSeams(map));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["segments"] = static_cast<double>(scene.map.road_segments.size());
}
BENCHMARK(BM_CloseDrivableSeams)->Arg(200)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond);

}  // namespace
