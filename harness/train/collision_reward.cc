#include "harness/train/collision_reward.h"

#include <algorithm>
#include <cmath>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "scoring/geometry2.h"
#include "scoring/scorer_config.h"

namespace wrft::train {

namespace {

fcl::Transform3d BoxPose(double x, double y, double yaw) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.translation() = fcl::Vector3d(x, y, 0.0);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

// Agent `f`'s speed at future step `step` (m/s), from its poses 0.1 s apart.
double AgentSpeedMps(const AgentFuture& f, int step) {
  const int a = step > 0 && f.present[step - 1] ? step - 1 : step;
  const int b = a == step ? std::min(step + 1, kFutureSteps - 1) : step;
  if (a == b || !f.present[b]) return 0.0;
  const double dt = 0.1 * (b - a);
  return std::hypot(f.pose[3 * b] - f.pose[3 * a], f.pose[3 * b + 1] - f.pose[3 * a + 1]) / dt;
}

// Whether an overlap with agent `f` at `step` is the ego's fault (CollisionRule::kAtFault), the
// ego's rear axle at X_rear moving at ego_speed_mps; the thresholds are the PDM scorer's. An agent
// whose contact is not the ego's fault is ignored from then on, as the scorer's NC does.
bool EgoAtFault(const AgentFuture& f, int step, const Pose2& X_rear, double ego_speed_mps) {
  static const scoring::ScorerConfig kNavsim;
  if (ego_speed_mps <= kNavsim.stopped_speed_mps) return false;
  if (AgentSpeedMps(f, step) <= kNavsim.stopped_speed_mps) return true;
  const Point2 agent{f.pose[3 * step], f.pose[3 * step + 1]};
  return scoring::BearingDeg(X_rear, agent) <= kNavsim.rear_collision_angle_deg;
}

// The ego's and the agents' boxes (FCL) for one set of futures: whether the ego box centred at
// (cx, cy, yaw) overlaps agent a's at future step `step`, after a cheap test of the two bounding
// circles.
class AgentOverlap {
 public:
  AgentOverlap(const std::vector<AgentFuture>& agents, const scoring::VehicleParams& v)
      : agents_(agents),
        ego_box_(std::make_shared<fcl::Boxd>(v.LengthM(), v.width_m, 2.0)),
        ego_radius_(std::hypot(v.HalfLengthM(), v.HalfWidthM())) {
    for (const AgentFuture& a : agents)
      boxes_.push_back(std::make_shared<fcl::Boxd>(std::max(0.1f, a.length_m), std::max(0.1f, a.width_m), 2.0));
  }

  bool Overlaps(double cx, double cy, double yaw, size_t a, int step) const {
    const AgentFuture& f = agents_[a];
    const double ax = f.pose[3 * step], ay = f.pose[3 * step + 1];
    const double reach = ego_radius_ + 0.5 * std::hypot(f.length_m, f.width_m);
    if ((ax - cx) * (ax - cx) + (ay - cy) * (ay - cy) > reach * reach) return false;
    const fcl::CollisionObjectd ego(ego_box_, BoxPose(cx, cy, yaw));
    const fcl::CollisionObjectd other(boxes_[a], BoxPose(ax, ay, f.pose[3 * step + 2]));
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&ego, &other, request, result);
    return result.isCollision();
  }

 private:
  const std::vector<AgentFuture>& agents_;
  std::shared_ptr<fcl::Boxd> ego_box_;
  std::vector<std::shared_ptr<fcl::Boxd>> boxes_;
  double ego_radius_;
};

}  // namespace

std::vector<double> PointHeadings(const float* xy, int T) {
  std::vector<double> yaws(T);
  double prev_x = 0.0, prev_y = 0.0, yaw = 0.0;
  for (int j = 0; j < T; ++j) {
    const double x = xy[2 * j], y = xy[2 * j + 1];
    if (std::hypot(x - prev_x, y - prev_y) >= 0.05) {
      double step_yaw = std::atan2(y - prev_y, x - prev_x);
      // A step more than 90 degrees off the heading is the car backing up: it keeps facing the
      // way it faced (its box must not turn round and leave the space ahead of its rear axle).
      if (std::cos(step_yaw - yaw) < 0.0) step_yaw = std::atan2(prev_y - y, prev_x - x);
      yaw = step_yaw;
    }
    prev_x = x;
    prev_y = y;
    yaws[j] = yaw;
  }
  return yaws;
}

Trajectory SampleAsPlan(const float* xy, int T, double interval_s) {
  const std::vector<double> yaws = PointHeadings(xy, T);
  std::vector<TrajectoryPoint> pts;
  for (int i = 0; i < T; ++i)
    pts.push_back({(i + 1) * interval_s, xy[2 * i], xy[2 * i + 1], yaws[i]});
  return Trajectory(std::move(pts));
}

namespace {

// Point j of one sample as the rewards read it: the rear axle (x, y), its heading
// (PointHeadings), its speed from the previous point (the origin for the first), the box centre
// and the agents' future step at its time.
struct SamplePoint {
  double x, y, yaw, speed_mps, cx, cy;
  int step;
};

std::vector<SamplePoint> SamplePoints(const float* xy, int T, double interval_s,
                                      const scoring::VehicleParams& v) {
  const std::vector<double> yaws = PointHeadings(xy, T);
  std::vector<SamplePoint> points(T);
  double prev_x = 0.0, prev_y = 0.0;
  for (int j = 0; j < T; ++j) {
    SamplePoint& p = points[j];
    p.x = xy[2 * j];
    p.y = xy[2 * j + 1];
    p.yaw = yaws[j];
    p.speed_mps = std::hypot(p.x - prev_x, p.y - prev_y) / interval_s;
    prev_x = p.x;
    prev_y = p.y;
    p.cx = p.x + v.RearAxleToCenterM() * std::cos(p.yaw);
    p.cy = p.y + v.RearAxleToCenterM() * std::sin(p.yaw);
    p.step = static_cast<int>(std::lround((j + 1) * interval_s / 0.1));
  }
  return points;
}

}  // namespace

std::vector<float> CollisionRewards(const float* xy, int G, int T, double interval_s,
                                    const std::vector<AgentFuture>& agents,
                                    const scoring::VehicleParams& v, CollisionRule rule) {
  std::vector<float> rewards(static_cast<size_t>(G) * T, 0.0f);
  const AgentOverlap overlap(agents, v);
  for (int g = 0; g < G; ++g) {
    const std::vector<SamplePoint> points = SamplePoints(xy + g * T * 2, T, interval_s, v);
    std::vector<char> ignored(agents.size(), 0);  // kAtFault: agents not the ego's fault
    bool crashed = false;
    for (int j = 0; j < T; ++j) {
      if (!crashed) {
        const SamplePoint& p = points[j];
        const int step = p.step;
        for (size_t a = 0; a < agents.size() && !crashed; ++a) {
          const AgentFuture& f = agents[a];
          if (step >= kFutureSteps || !f.present[step] || ignored[a]) continue;
          if (!overlap.Overlaps(p.cx, p.cy, p.yaw, a, step)) continue;
          if (rule == CollisionRule::kAnyOverlap ||
              EgoAtFault(f, step, Pose2{p.x, p.y, p.yaw}, p.speed_mps)) {
            crashed = true;
          } else {
            ignored[a] = 1;
          }
        }
      }
      if (crashed) rewards[g * T + j] = -1.0f;
    }
  }
  return rewards;
}

std::vector<float> TimeToCollisionRewards(const float* xy, int G, int T, double interval_s,
                                          const std::vector<AgentFuture>& agents,
                                          const scoring::VehicleParams& v) {
  static const scoring::ScorerConfig kNavsim;
  std::vector<float> rewards(static_cast<size_t>(G) * T, 0.0f);
  const AgentOverlap overlap(agents, v);
  for (int g = 0; g < G; ++g) {
    const std::vector<SamplePoint> points = SamplePoints(xy + g * T * 2, T, interval_s, v);
    std::vector<char> ignored(agents.size(), 0);  // met, but not ahead: not a TTC violation
    bool violated = false;
    for (int j = 0; j < T && !violated; ++j) {
      const SamplePoint& p = points[j];
      if (p.speed_mps < kNavsim.ttc_min_ego_speed_mps) continue;
      for (double lookahead_s : kNavsim.ttc_lookaheads_s) {
        const int at = p.step + static_cast<int>(std::lround(lookahead_s / 0.1));
        if (at >= kFutureSteps) continue;
        const double d = lookahead_s * p.speed_mps;
        for (size_t a = 0; a < agents.size() && !violated; ++a) {
          const AgentFuture& f = agents[a];
          if (!f.present[at] || ignored[a]) continue;
          if (!overlap.Overlaps(p.cx + d * std::cos(p.yaw), p.cy + d * std::sin(p.yaw), p.yaw, a,
                                at)) {
            continue;
          }
          const Point2 agent{f.pose[3 * at], f.pose[3 * at + 1]};
          if (scoring::BearingDeg(Pose2{p.x, p.y, p.yaw}, agent) < kNavsim.ttc_ahead_angle_deg) {
            violated = true;
          } else {
            ignored[a] = 1;
          }
        }
        if (violated) break;
      }
      if (violated) {
        for (int k = j; k < T; ++k) rewards[static_cast<size_t>(g) * T + k] = -1.0f;
      }
    }
  }
  return rewards;
}

void CombineByMinimum(std::vector<float>& rewards, const std::vector<float>& term, double weight) {
  if (rewards.size() != term.size())
    throw std::invalid_argument("CombineByMinimum: " + std::to_string(term.size()) +
                                " term rewards for " + std::to_string(rewards.size()) + " points");
  const float w = static_cast<float>(weight);
  for (size_t k = 0; k < rewards.size(); ++k) rewards[k] = std::min(rewards[k], w * term[k]);
}

}  // namespace wrft::train
