// A hand-built plan for the plan wrappers' tests: 8 poses 0.5 s apart straight along +x (the ego
// frame), at these x (m).
#pragma once

#include <vector>

#include "core/trajectory.h"

namespace wrft::harness::testing {

inline Trajectory PlanAlongX(const std::vector<double>& x_m) {
  std::vector<TrajectoryPoint> pts;
  for (size_t i = 0; i < x_m.size(); ++i) pts.push_back({0.5 * (i + 1), x_m[i], 0.0, 0.0});
  return Trajectory(std::move(pts));
}

}  // namespace wrft::harness::testing
