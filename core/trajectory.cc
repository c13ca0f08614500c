// Trajectory construction and validation.
#include "core/trajectory.h"

#include <cmath>
#include <stdexcept>

namespace wrft {

Trajectory Trajectory::FromPoses(const std::vector<TrajectoryPoint>& poses_without_time,
                                 double interval_s) {
  std::vector<TrajectoryPoint> pts = poses_without_time;
  for (size_t i = 0; i < pts.size(); ++i) pts[i].t_s = interval_s * static_cast<double>(i + 1);
  return Trajectory(std::move(pts));
}

std::string Trajectory::Validate(size_t min_points) const {
  if (points_.size() < min_points) {
    return "trajectory has " + std::to_string(points_.size()) + " poses, needs at least " +
           std::to_string(min_points);
  }
  for (size_t i = 0; i < points_.size(); ++i) {
    const TrajectoryPoint& p = points_[i];
    const char* bad = !std::isfinite(p.t_s)       ? "t"
                      : !std::isfinite(p.x_m)     ? "x"
                      : !std::isfinite(p.y_m)     ? "y"
                      : !std::isfinite(p.yaw_rad) ? "yaw"
                                                  : nullptr;
    if (bad) return "pose " + std::to_string(i) + " field " + bad + " is not finite";
    if (i > 0 && !(p.t_s > points_[i - 1].t_s)) {
      return "pose " + std::to_string(i) + " time " + std::to_string(p.t_s) +
             " s is not after the previous pose's " + std::to_string(points_[i - 1].t_s) + " s";
    }
  }
  return "";
}

void Trajectory::ValidateOrThrow(const std::string& what, size_t min_points) const {
  const std::string why = Validate(min_points);
  if (!why.empty()) throw std::invalid_argument(what + ": " + why);
}

}  // namespace wrft
