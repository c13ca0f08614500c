#include "harness/eval/plan_blend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace wrft::harness {

namespace {

double BlendAngle(double from_rad, double to_rad, double w) {
  return WrapAngle(from_rad + w * WrapAngle(to_rad - from_rad));
}

// The previous plan's poses in the current ego frame, its planning-time origin first (t = 0).
std::vector<TrajectoryPoint> PreviousInCurrentFrame(const Trajectory& previous_plan,
                                                    const Pose2& X_W_previous_ego,
                                                    const Pose2& X_W_ego) {
  const Pose2 X_E_previous = X_W_ego.Inverse() * X_W_previous_ego;
  std::vector<TrajectoryPoint> out;
  out.push_back({0.0, X_E_previous.x, X_E_previous.y, X_E_previous.yaw_rad});
  for (const TrajectoryPoint& p : previous_plan.points()) {
    const Pose2 X_E_p = X_E_previous * Pose2{p.x_m, p.y_m, p.yaw_rad};
    out.push_back({p.t_s, X_E_p.x, X_E_p.y, X_E_p.yaw_rad});
  }
  return out;
}

TrajectoryPoint BlendInTime(const TrajectoryPoint& q, const std::vector<TrajectoryPoint>& prev,
                            double tau_s, double w) {
  if (tau_s > prev.back().t_s) return q;
  for (size_t i = 1; i < prev.size(); ++i) {
    if (tau_s > prev[i].t_s) continue;
    const TrajectoryPoint& a = prev[i - 1];
    const TrajectoryPoint& b = prev[i];
    const double u = (tau_s - a.t_s) / (b.t_s - a.t_s);
    const double x = a.x_m + u * (b.x_m - a.x_m), y = a.y_m + u * (b.y_m - a.y_m);
    const double yaw = BlendAngle(a.yaw_rad, b.yaw_rad, u);
    return {q.t_s, q.x_m + w * (x - q.x_m), q.y_m + w * (y - q.y_m), BlendAngle(q.yaw_rad, yaw, w)};
  }
  return q;
}

// The path's poses without those within 1 cm of the last one kept (segments of no length).
std::vector<TrajectoryPoint> PathPolyline(const std::vector<TrajectoryPoint>& path) {
  std::vector<TrajectoryPoint> kept{path.front()};
  for (size_t i = 1; i < path.size(); ++i) {
    if (std::hypot(path[i].x_m - kept.back().x_m, path[i].y_m - kept.back().y_m) >= 0.01) {
      kept.push_back(path[i]);
    }
  }
  return kept;
}

// The displacement across the polyline (at least two poses, PathPolyline's) from q to its
// nearest foot on it (the last segment extends beyond its end) and the heading there,
// interpolated between the segment's poses.
void AcrossPath(const std::vector<TrajectoryPoint>& polyline, const TrajectoryPoint& q,
                Point2* across, double* yaw_rad) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < polyline.size(); ++i) {
    const TrajectoryPoint& a = polyline[i - 1];
    const TrajectoryPoint& b = polyline[i];
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    double u = ((q.x_m - a.x_m) * dx + (q.y_m - a.y_m) * dy) / (dx * dx + dy * dy);
    u = std::max(0.0, i + 1 == polyline.size() ? u : std::min(1.0, u));
    const Point2 f{a.x_m + u * dx, a.y_m + u * dy};
    const double d = std::hypot(q.x_m - f.x, q.y_m - f.y);
    if (d < best) {
      best = d;
      // Only the part of q -> f across the segment: a foot clamped to a segment's start moves
      // nothing along it.
      const double len = std::hypot(dx, dy), nx = -dy / len, ny = dx / len;
      const double across_m = (f.x - q.x_m) * nx + (f.y - q.y_m) * ny;
      *across = {across_m * nx, across_m * ny};
      *yaw_rad = BlendAngle(a.yaw_rad, b.yaw_rad, std::min(1.0, u));
    }
  }
}

// kPath's rule: each point of new_plan_ego moved by w across the path through `poses` (the
// other plan's origin first, in the new plan's frame).
Trajectory BlendAcrossPath(const Trajectory& new_plan_ego,
                           const std::vector<TrajectoryPoint>& poses,
                           const PlanBlendOptions& options) {
  const double w = options.weight_previous;
  const std::vector<TrajectoryPoint> polyline = PathPolyline(poses);
  if (polyline.size() < 2) return new_plan_ego;  // a standing plan: no path
  std::vector<TrajectoryPoint> out;
  out.reserve(new_plan_ego.size());
  for (const TrajectoryPoint& q : new_plan_ego.points()) {
    Point2 across;
    double foot_yaw = 0.0;
    AcrossPath(polyline, q, &across, &foot_yaw);
    double w_here = w;
    if (options.gate_scale_m > 0.0) {
      const double d_over_scale = std::hypot(across.x, across.y) / options.gate_scale_m;
      w_here *= std::exp(-d_over_scale * d_over_scale);
    }
    out.push_back({q.t_s, q.x_m + w_here * across.x, q.y_m + w_here * across.y,
                   BlendAngle(q.yaw_rad, foot_yaw, w_here)});
  }
  return Trajectory(std::move(out));
}

}  // namespace

Trajectory BlendWithPreviousPlan(const Trajectory& new_plan_ego, const Trajectory& previous_plan,
                                 const Pose2& X_W_previous_ego, const Pose2& X_W_ego, double dt_s,
                                 const PlanBlendOptions& options) {
  const double w = options.weight_previous;
  if (!(w > 0.0) || !(dt_s > 0.0) || previous_plan.empty() || !new_plan_ego.Validate().empty() ||
      !previous_plan.Validate().empty() || dt_s > previous_plan.points().back().t_s) {
    return new_plan_ego;
  }
  const std::vector<TrajectoryPoint> prev =
      PreviousInCurrentFrame(previous_plan, X_W_previous_ego, X_W_ego);
  std::vector<TrajectoryPoint> out;
  out.reserve(new_plan_ego.size());
  if (options.mode == PlanBlendMode::kTime) {
    for (const TrajectoryPoint& q : new_plan_ego.points()) {
      out.push_back(BlendInTime(q, prev, q.t_s + dt_s, w));
    }
    return Trajectory(std::move(out));
  }
  return BlendAcrossPath(new_plan_ego, prev, options);
}

Trajectory BlendWithPreviousPlan(const Trajectory& new_plan_ego, const PreviousPlan& previous,
                                 const PlanBlendOptions& options) {
  return BlendWithPreviousPlan(new_plan_ego, previous.plan, previous.X_W_previous_ego,
                               previous.X_W_ego, previous.dt_s, options);
}

Trajectory PlanBlender::Blend(const Trajectory& new_plan_ego, const Pose2& X_W_ego, double time_s,
                              PreviousPlan* used) {
  PreviousPlan previous;
  previous.X_W_ego = X_W_ego;
  if (time_s > previous_time_s_) {
    previous.plan = previous_plan_;
    previous.X_W_previous_ego = previous_X_W_ego_;
    previous.dt_s = time_s - previous_time_s_;
  }
  Trajectory blended = BlendWithPreviousPlan(new_plan_ego, previous, options_);
  previous_plan_ = blended;
  previous_X_W_ego_ = X_W_ego;
  previous_time_s_ = time_s;
  if (used) *used = std::move(previous);
  return blended;
}

Trajectory BlendWithGuidePlan(const Trajectory& new_plan_ego, const Trajectory& guide_plan_ego,
                              const PlanBlendOptions& options) {
  if (!(options.weight_previous > 0.0) || guide_plan_ego.empty() ||
      !new_plan_ego.Validate().empty() || !guide_plan_ego.Validate().empty()) {
    return new_plan_ego;
  }
  return BlendAcrossPath(new_plan_ego, PreviousInCurrentFrame(guide_plan_ego, Pose2{}, Pose2{}),
                         options);
}

}  // namespace wrft::harness
