// A polyline path with arc length: projection of points (progress along it) and poses at a given
// progress. PDM-Closed drives along it and EP measures progress on it.
#pragma once

#include <vector>

#include "core/pose2.h"

namespace wrft::scoring {

class Path {
 public:
  Path() = default;
  // Consecutive duplicate points are dropped; needs at least 2 distinct points to be non-empty.
  explicit Path(const std::vector<Point2>& points);

  bool empty() const { return points_.size() < 2; }
  double LengthM() const { return empty() ? 0.0 : s_.back(); }
  const std::vector<Point2>& points() const { return points_; }
  // Arc length at each of points(), m.
  const std::vector<double>& arc_lengths_m() const { return s_; }

  // Arc length of the point of the path closest to p (clamped to [0, length]).
  double Project(const Point2& p) const;
  // Signed lateral offset of p from the path at its projection (left positive).
  double LateralOffset(const Point2& p) const;
  // Pose at arc length s (clamped); heading of the segment there.
  Pose2 PoseAt(double s_m) const;
  // The path shifted sideways by offset_m (left positive), vertices moved along the bisector.
  Path Offset(double offset_m) const;

 private:
  struct Projection {
    double s_m;
    double lateral_m;
  };
  Projection ProjectFull(const Point2& p) const;

  std::vector<Point2> points_;
  std::vector<double> s_;  // cumulative arc length at each point
};

}  // namespace wrft::scoring
