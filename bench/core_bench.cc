// Throughput of the core frame transforms used on every agent every step.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/camera_rig.h"
#include "core/pose2.h"

namespace {

void BM_WorldToEgoPoints(benchmark::State& state) {
  const wrft::Pose2 X_WE{100.0, 50.0, 0.3};
  std::vector<wrft::Point2> points(1000);
  for (size_t i = 0; i < points.size(); ++i) points[i] = {0.1 * i, -0.05 * i};
  for (auto _ : state) {
    const wrft::Pose2 X_EW = X_WE.Inverse();
    for (const auto& p : points) benchmark::DoNotOptimize(X_EW * p);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_WorldToEgoPoints);

void BM_ProjectEgoPoint(benchmark::State& state) {
  wrft::Camera cam;
  cam.K = {1000.0, 1000.0, 960.0, 540.0};
  cam.width_px = 1920;
  cam.height_px = 1080;
  cam.X_EC = wrft::MakeCameraPose({1.5, 0.0, 1.5}, 0.0, 0.05);
  double x = 5.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(wrft::ProjectEgoPoint(cam, {x, 1.0, 0.0}));
    x = x > 50.0 ? 5.0 : x + 0.01;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ProjectEgoPoint);

}  // namespace
