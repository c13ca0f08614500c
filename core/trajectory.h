// A planned or executed trajectory: poses (x, y, yaw) at times relative to planning time. A
// policy's plan is in the ego frame (rear axle, x forward, y left); which frame a Trajectory is in
// is said by the name of the variable holding it (traj_ego, traj_world).
#pragma once

#include <string>
#include <vector>

namespace wrft {

struct TrajectoryPoint {
  double t_s = 0.0;  // relative to planning time
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

class Trajectory {
 public:
  Trajectory() = default;
  explicit Trajectory(std::vector<TrajectoryPoint> points) : points_(std::move(points)) {}
  // NAVSIM's plan layout: poses[i] at t = (i + 1) * interval_s.
  static Trajectory FromPoses(const std::vector<TrajectoryPoint>& poses_without_time,
                              double interval_s);

  const std::vector<TrajectoryPoint>& points() const { return points_; }
  size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  const TrajectoryPoint& operator[](size_t i) const { return points_[i]; }

  // Empty string when valid; otherwise why not: empty, a non-finite value (which point and
  // field) or a time not strictly after the previous one.
  std::string Validate(size_t min_points = 1) const;
  // Throws std::invalid_argument with Validate()'s message, prefixed by `what`.
  void ValidateOrThrow(const std::string& what, size_t min_points = 1) const;

 private:
  std::vector<TrajectoryPoint> points_;
};

}  // namespace wrft
