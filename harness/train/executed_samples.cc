#include "harness/train/executed_samples.h"

#include <cstddef>

namespace wrft::train {

std::vector<float> SamplesAsExecuted(const float* samples_xy, int G, int T, double interval_s,
                                     const harness::PreviousPlan& previous, double weight) {
  std::vector<float> out(samples_xy, samples_xy + static_cast<size_t>(G) * T * 2);
  if (!(weight > 0.0)) return out;
  for (int g = 0; g < G; ++g) {
    float* sample = out.data() + static_cast<size_t>(g) * T * 2;
    // The blend moves positions only; the headings it returns are not read (the rewards take
    // theirs from the points, PointHeadings).
    std::vector<TrajectoryPoint> pts;
    for (int j = 0; j < T; ++j)
      pts.push_back({(j + 1) * interval_s, sample[2 * j], sample[2 * j + 1], 0.0});
    const Trajectory blended = harness::BlendWithPreviousPlan(
        Trajectory(std::move(pts)), previous, {weight, harness::PlanBlendMode::kPath});
    for (int j = 0; j < T; ++j) {
      sample[2 * j] = static_cast<float>(blended[j].x_m);
      sample[2 * j + 1] = static_cast<float>(blended[j].y_m);
    }
  }
  return out;
}

}  // namespace wrft::train
