// Plans kept behind the lead the lead head sees (plan_lead_stop.h).
#include "harness/eval/plan_lead_stop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace wrft::harness {

Trajectory KeepBehindLead(const Trajectory& plan_ego, double probability, double gap_m,
                          double speed_mps, const LeadStopOptions& options) {
  if (!plan_ego.Validate().empty()) return plan_ego;
  if (!(probability >= options.min_probability) || !(speed_mps < options.standing_below_mps) ||
      !std::isfinite(gap_m) || !std::isfinite(speed_mps)) {
    return plan_ego;
  }
  // The path: the ego's pose at planning time (origin, heading 0), then the plan's poses.
  std::vector<TrajectoryPoint> vertices{TrajectoryPoint{}};
  for (const TrajectoryPoint& p : plan_ego.points()) vertices.push_back(p);
  std::vector<double> arc_m{0.0};
  for (size_t i = 1; i < vertices.size(); ++i) {
    arc_m.push_back(arc_m.back() + std::hypot(vertices[i].x_m - vertices[i - 1].x_m,
                                              vertices[i].y_m - vertices[i - 1].y_m));
  }
  const double lead_speed_mps = options.lead_keeps_speed ? std::max(0.0, speed_mps) : 0.0;
  std::vector<TrajectoryPoint> points = plan_ego.points();
  bool moved = false;
  for (size_t i = 0; i < points.size(); ++i) {
    const double stop_m = std::max(
        0.0, gap_m + lead_speed_mps * points[i].t_s - options.front_length_m - options.margin_m);
    if (arc_m[i + 1] <= stop_m) continue;
    // The point stop_m along the path: on segment k-1 -> k, the first with arc_m[k] >= stop_m
    // (k <= i + 1, since arc_m[i + 1] > stop_m).
    size_t k = 1;
    while (arc_m[k] < stop_m) ++k;
    const double length = arc_m[k] - arc_m[k - 1];
    const double f = length > 0.0 ? (stop_m - arc_m[k - 1]) / length : 0.0;
    const TrajectoryPoint& a = vertices[k - 1];
    const TrajectoryPoint& b = vertices[k];
    points[i].x_m = a.x_m + f * (b.x_m - a.x_m);
    points[i].y_m = a.y_m + f * (b.y_m - a.y_m);
    points[i].yaw_rad = a.yaw_rad + f * std::remainder(b.yaw_rad - a.yaw_rad, 2.0 * M_PI);
    moved = true;
  }
  return moved ? Trajectory(std::move(points)) : plan_ego;
}

double LeadGapTrack::Add(double time_s, double gap_m, double ego_speed_mps) {
  if (!entries_.empty()) {
    const Entry& last = entries_.back();
    const double dt = time_s - last.time_s;
    // Another object: more than 5 m nearer than a lead standing since the last plan would be, or
    // more than 5 m further than the last gap.
    const double standing_m = last.gap_m - std::max(0.0, last.ego_speed_mps) * dt;
    if (!(dt > 0.0) || gap_m < standing_m - 5.0 || gap_m > last.gap_m + 5.0) entries_.clear();
  }
  entries_.push_back({time_s, gap_m, ego_speed_mps});
  while (static_cast<int>(entries_.size()) > plans_) entries_.pop_front();
  if (entries_.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mt = 0, mg = 0, mv = 0;
  for (const Entry& e : entries_) {
    mt += e.time_s;
    mg += e.gap_m;
    mv += e.ego_speed_mps;
  }
  const double n = static_cast<double>(entries_.size());
  mt /= n;
  mg /= n;
  mv /= n;
  double stt = 0, stg = 0;
  for (const Entry& e : entries_) {
    stt += (e.time_s - mt) * (e.time_s - mt);
    stg += (e.time_s - mt) * (e.gap_m - mg);
  }
  return std::max(0.0, mv + stg / stt);
}

double LeadSpeedReader::Read(double time_s, double probability, double gap_m, double head_speed_mps,
                             double ego_speed_mps) {
  if (check_ == LeadSpeedCheck::kHeadOnly) return head_speed_mps;
  const bool sure = probability >= min_probability_;
  if (!(time_s > last_time_s_) || !sure) track_.Lose();  // a new episode, or the lead is lost
  last_time_s_ = time_s;
  if (!sure) return head_speed_mps;
  const double tracked = track_.Add(time_s, gap_m, ego_speed_mps);
  if (std::isnan(tracked)) return head_speed_mps;  // fewer than two plans tracked
  return check_ == LeadSpeedCheck::kLowerOfBoth ? std::min(head_speed_mps, tracked)
                                                : std::max(head_speed_mps, tracked);
}

}  // namespace wrft::harness
