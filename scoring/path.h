// A polyline path with arc length: projection of points (progress along it) and poses at a given
// progress. PDM-Closed drives along it and EP measures progress on it.
#pragma once

#include <cstddef>
#include <vector>

#include "core/pose2.h"

namespace wrft::scoring {

class Path {
 public:
  Path() = default;
  // Consecutive duplicate points are dropped; needs at least 2 distinct points to be non-empty.
  // Each vertex's heading is that of the segment leaving it (the last one's, the segment
  // arriving), as nuPlan's discrete paths give their states.
  explicit Path(const std::vector<Point2>& points);
  // With each point's heading given (rad; one per point, kept with its point).
  Path(const std::vector<Point2>& points, const std::vector<double>& headings_rad);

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
  // Pose at arc length s (clamped) with the heading interpolated linearly between the vertices'
  // (unwrapped) headings: NAVSIM's PDMPath.interpolate, which PDM-Closed's proposals follow.
  Pose2 InterpolatedPoseAt(double s_m) const;
  // NAVSIM's parallel path: every vertex moved offset_m (left positive) along the normal of its
  // own heading, keeping that heading.
  Path Offset(double offset_m) const;

 private:
  struct Projection {
    double s_m;
    double lateral_m;
  };
  Projection ProjectFull(const Point2& p) const;
  // The segment holding arc length s (clamped; needs a non-empty path) and the fraction along it.
  struct Located {
    size_t segment;
    double u;
  };
  Located Locate(double s_m) const;

  std::vector<Point2> points_;
  std::vector<double> s_;        // cumulative arc length at each point
  std::vector<double> heading_;  // at each point, unwrapped, rad
};

}  // namespace wrft::scoring
