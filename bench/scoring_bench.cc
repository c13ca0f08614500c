// Scoring throughput: PDMS proposals per second and PDM-Closed plans per second on one core, and
// how they scale with agents and map size. Items/s in the output is the figure to read.
#include <benchmark/benchmark.h>

#include "bench/synthetic_scene.h"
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

}  // namespace
