#include "harness/train/reverse_reward.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace wrft::train {

std::vector<float> ReverseRewards(const float* samples_xy, int G, int T, double tolerance_m) {
  if (!(tolerance_m >= 0.0 && std::isfinite(tolerance_m)))
    throw std::invalid_argument("ReverseRewards: tolerance_m must be a finite number >= 0, got " +
                                std::to_string(tolerance_m));
  std::vector<float> rewards(static_cast<size_t>(G) * T, 0.0f);
  for (int g = 0; g < G; ++g) {
    const float* xy = samples_xy + static_cast<size_t>(g) * T * 2;
    for (int j = 0; j < T; ++j) {
      if (xy[2 * j] < -tolerance_m) {
        for (int k = j; k < T; ++k) rewards[static_cast<size_t>(g) * T + k] = -1.0f;
        break;
      }
    }
  }
  return rewards;
}

}  // namespace wrft::train
