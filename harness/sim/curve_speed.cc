// Curve speed from the path's heading change, with a braking preview.
#include "harness/sim/curve_speed.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/pose2.h"

namespace wrft::harness {

double PathCurvaturePerM(const scoring::Path& path, double s_m, double window_m) {
  if (path.empty()) return 0.0;
  const double s0 = std::clamp(s_m - window_m, 0.0, path.LengthM());
  const double s1 = std::clamp(s_m + window_m, 0.0, path.LengthM());
  if (s1 - s0 < 1e-6) return 0.0;
  const double turned = WrapAngle(path.PoseAt(s1).yaw_rad - path.PoseAt(s0).yaw_rad);
  return std::abs(turned) / (s1 - s0);
}

double CurveSpeedCapMps(const scoring::Path& path, double s_m, const CurveSpeedParams& p) {
  double cap = std::numeric_limits<double>::infinity();
  if (path.empty()) return cap;
  const double end = std::min(path.LengthM(), s_m + p.lookahead_m);
  for (double s = std::max(0.0, s_m); s <= end; s += p.sample_step_m) {
    const double curvature = PathCurvaturePerM(path, s, p.curvature_window_m);
    if (curvature < 1e-6) continue;
    const double v_curve = std::sqrt(p.lateral_accel_mps2 / curvature);
    cap = std::min(cap, std::sqrt(v_curve * v_curve + 2.0 * p.decel_mps2 * (s - s_m)));
  }
  return std::max(cap, p.min_speed_mps);
}

}  // namespace wrft::harness
