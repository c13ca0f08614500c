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
  // With each point's heading given (rad; one per point, kept with its point). Where a point
  // repeats the one before (two lanes' discrete paths joined), the point is kept once with both
  // headings: the first arriving, the second leaving, as NAVSIM's PDMPath keeps both states.
  Path(const std::vector<Point2>& points, const std::vector<double>& headings_rad);

  bool empty() const { return points_.size() < 2; }
  double LengthM() const { return empty() ? 0.0 : s_.back(); }
  const std::vector<Point2>& points() const { return points_; }

  // Arc length of the point of the path closest to p (clamped to [0, length]).
  double Project(const Point2& p) const;
  // Signed lateral offset of p from the path at its projection (left positive).
  double LateralOffset(const Point2& p) const;
  // Pose at arc length s (clamped); heading of the segment there.
  Pose2 PoseAt(double s_m) const;
  // Pose at arc length s (clamped) with the heading interpolated linearly between the vertices'
  // (unwrapped) headings: NAVSIM's PDMPath.interpolate, which PDM-Closed's proposals follow (at a
  // joined point exactly, the arriving heading, as scipy's interp1d takes the segment before).
  Pose2 InterpolatedPoseAt(double s_m) const;
  // NAVSIM's parallel path: every state moved offset_m (left positive) along the normal of its
  // own heading, keeping that heading (a joined point's two states become two points).
  Path Offset(double offset_m) const;
  // The same polyline with points added along every segment that overlaps [s_from, s_to] so that
  // none there is longer than spacing_m; every point there heads along the secant through the
  // path's points tangent_half_window_m before and after it (a smooth curve's tangent, as a
  // densely drawn map gives it; the path's own headings elsewhere). Arc lengths are unchanged.
  Path Densified(double spacing_m, double s_from_m, double s_to_m,
                 double tangent_half_window_m) const;
  // The polyline without the points that lie on the straight line through their neighbours.
  static std::vector<Point2> WithoutCollinearPoints(const std::vector<Point2>& line);
  // NAVSIM's PDMPath.substring: the states with arc length in [s_begin, s_end] (a joined point
  // counts twice) when there are at least two, else the exact piece between the two arc lengths.
  std::vector<Point2> Substring(double s_begin_m, double s_end_m) const;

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
  // Point i's states: one, or two at a joined point (state 0 arriving, state 1 leaving).
  size_t StateCount(size_t i) const { return heading_out_[i] == heading_in_[i] ? 1 : 2; }
  double StateHeading(size_t i, size_t state) const {
    return state == 0 ? heading_in_[i] : heading_out_[i];
  }

  std::vector<Point2> points_;
  std::vector<double> s_;            // cumulative arc length at each point
  std::vector<double> heading_in_;   // at each point, arriving, unwrapped, rad
  std::vector<double> heading_out_;  // leaving; differs from heading_in_ only at a joined point
};

}  // namespace wrft::scoring
