#include "harness/train/offroad_reward.h"

#include "harness/train/collision_reward.h"
#include "scoring/geometry2.h"

namespace wrft::train {

std::vector<float> OffRoadRewards(const float* samples_xy, int G, int T, const Pose2& X_W_ego,
                                  const scoring::PolygonLayer& drivable,
                                  const scoring::VehicleParams& vehicle) {
  std::vector<float> rewards(static_cast<size_t>(G) * T, 0.0f);
  for (int g = 0; g < G; ++g) {
    const float* xy = samples_xy + static_cast<size_t>(g) * T * 2;
    const std::vector<double> yaws = PointHeadings(xy, T);
    bool off = false;
    for (int j = 0; j < T && !off; ++j) {
      const Pose2 X_W_rear = X_W_ego * Pose2{xy[2 * j], xy[2 * j + 1], yaws[j]};
      for (const Point2& corner : scoring::EgoCorners(X_W_rear, vehicle)) {
        if (!drivable.AnyContains(corner)) off = true;
      }
      if (off) {
        for (int k = j; k < T; ++k) rewards[static_cast<size_t>(g) * T + k] = -1.0f;
      }
    }
  }
  return rewards;
}

}  // namespace wrft::train
