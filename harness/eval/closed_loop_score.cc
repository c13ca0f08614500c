// Collision events and nuPlan's closed-loop score of one executed episode.
#include "harness/eval/closed_loop_score.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "scoring/comfort.h"
#include "scoring/geometry2.h"

namespace wrft::harness {

namespace {

constexpr double kStoppedMps = 0.05;         // ego / agent stopped (collisions)
constexpr double kBehindDeg = 150.0;         // beyond it an agent is behind
constexpr double kAheadDeg = 30.0;           // TTC: within it an agent is ahead
constexpr double kDrivableToleranceM = 0.3;  // nuPlan's drivable-area max violation
constexpr double kMinProgressRatio = 0.2;
constexpr double kProgressFloorM = 2.0;  // nuPlan's score_progress_threshold
constexpr double kTtcBoundS = 0.95;
constexpr double kTtcMinSpeedMps = 0.005;
constexpr double kOverspeedScaleMps = 2.23;
constexpr double kDirectionWindowS = 1.0;
constexpr double kDirectionFullM = 2.0, kDirectionHalfM = 6.0;

Pose2 PoseOf(const scoring::SimState& s) { return {s.x_m, s.y_m, s.heading_rad}; }


CollisionTarget TargetOf(AgentClass cls) {
  if (cls == AgentClass::kPedestrian || cls == AgentClass::kBicycle) return CollisionTarget::kVru;
  if (IsStaticClass(cls)) return CollisionTarget::kStatic;
  return CollisionTarget::kVehicle;
}

Point2 CenterOf(const Pose2& X_rear, const scoring::VehicleParams& v) {
  return X_rear * Point2{v.RearAxleToCenterM(), 0.0};
}

// The first lane polygon holding p (index into map.lanes), -1 if none.
int LaneAt(const scoring::MapIndex& index, const Point2& p) {
  std::vector<int> lanes;
  index.lanes.Containing(p, &lanes);
  return lanes.empty() ? -1 : *std::min_element(lanes.begin(), lanes.end());
}

}  // namespace

std::vector<CollisionEvent> FindCollisionEvents(const EpisodeTrace& trace, const Map& map,
                                                const scoring::MapIndex& index,
                                                const scoring::VehicleParams& vehicle) {
  std::vector<CollisionEvent> events;
  std::set<std::string> touching;  // agents in contact at the previous step
  const size_t n = std::min(trace.ego.size(), trace.agents.size());
  for (size_t k = 0; k < n; ++k) {
    const Pose2 X = PoseOf(trace.ego[k]);
    const std::array<Point2, 4> ego = scoring::EgoCorners(X, vehicle);
    std::set<std::string> now;
    bool flags_known = false;
    scoring::EgoAreaFlags flags;
    for (const AgentBox& a : trace.agents[k]) {
      const std::array<Point2, 4> box = a.CornersWorld();
      if (!scoring::QuadsOverlap(ego, box)) continue;
      now.insert(a.id);
      if (touching.count(a.id)) continue;  // the same contact
      CollisionEvent e;
      e.step = static_cast<int>(k);
      e.agent_id = a.id;
      e.target = TargetOf(a.cls);
      const double ego_speed = std::hypot(trace.ego[k].vx_mps, trace.ego[k].vy_mps);
      const double agent_speed = std::hypot(a.velocity_world_mps.x, a.velocity_world_mps.y);
      if (ego_speed <= kStoppedMps) {
        e.kind = "stopped_ego";
      } else if (IsStaticClass(a.cls) || agent_speed <= kStoppedMps) {
        e.kind = "stopped_track";
        e.at_fault = true;
      } else if (scoring::BearingDeg(X, {a.X_W_center.x, a.X_W_center.y}) > kBehindDeg) {
        e.kind = "rear";
      } else if (scoring::SegmentIntersectsQuad(ego[0], ego[3], box)) {
        e.kind = "front";
        e.at_fault = true;
      } else {
        if (!flags_known) flags = scoring::ClassifyEgoArea(index, map, ego), flags_known = true;
        e.kind = "lateral";
        e.at_fault = flags.multiple_lanes || flags.non_drivable;
      }
      events.push_back(e);
    }
    touching = std::move(now);
  }
  return events;
}

ClosedLoopScore ScoreClosedLoop(const EpisodeTrace& trace, const std::vector<CollisionEvent>& events,
                                const Map& map, const scoring::MapIndex& index,
                                const scoring::Path& route, const scoring::VehicleParams& vehicle) {
  ClosedLoopScore s;
  const size_t n = trace.ego.size();
  if (n == 0) return s;
  const double dt = trace.dt_s;

  // At-fault collisions per target: vehicles and VRUs allow none, static objects one.
  int vehicles = 0, vrus = 0, statics = 0;
  for (const CollisionEvent& e : events) {
    if (!e.at_fault) continue;
    (e.target == CollisionTarget::kVehicle ? vehicles
     : e.target == CollisionTarget::kVru   ? vrus
                                           : statics)++;
  }
  s.no_at_fault_collisions = std::max(0.0, 1.0 - vehicles / 1.0) * std::max(0.0, 1.0 - vrus / 1.0) *
                             std::max(0.0, 1.0 - statics / 2.0);

  // Drivable area: a corner farther than 0.3 m outside it at any step.
  for (size_t k = 0; k < n && s.drivable_area_compliance > 0.0; ++k) {
    for (const Point2& c : scoring::EgoCorners(PoseOf(trace.ego[k]), vehicle)) {
      if (index.drivable.AnyContains(c)) continue;
      if (index.drivable.DistanceToNearest(c, kDrivableToleranceM) >= kDrivableToleranceM) {
        s.drivable_area_compliance = 0.0;
        break;
      }
    }
  }

  // Progress along the route (box centers projected on the route centerline), against the expert.
  auto progress = [&](const Pose2& first, const Pose2& last) {
    const Point2 a = CenterOf(first, vehicle), b = CenterOf(last, vehicle);
    return route.Project(b) - route.Project(a);
  };
  s.ego_progress_m = progress(PoseOf(trace.ego.front()), PoseOf(trace.ego.back()));
  if (trace.expert.size() >= 2) {
    const size_t last = std::min(trace.expert.size(), n) - 1;
    s.expert_progress_m = progress(trace.expert.front(), trace.expert[last]);
    s.progress_along_route =
        s.ego_progress_m < -kProgressFloorM
            ? 0.0
            : std::min(1.0, std::max(s.ego_progress_m, kProgressFloorM) /
                                std::max(s.expert_progress_m, kProgressFloorM));
  }
  s.making_progress = s.progress_along_route >= kMinProgressRatio ? 1.0 : 0.0;

  // The box center and the lane under it at every step (driving direction, speed limit).
  std::vector<Point2> centers(n);
  std::vector<int> lane_at(n);
  for (size_t k = 0; k < n; ++k) {
    centers[k] = CenterOf(PoseOf(trace.ego[k]), vehicle);
    lane_at[k] = LaneAt(index, centers[k]);
  }

  // Driving direction: progress along the lane under the box center, summed over 1 s; the worst
  // backwards sum decides.
  {
    const int window = static_cast<int>(std::lround(kDirectionWindowS / dt));
    std::vector<double> step_m(n, 0.0);
    int previous_lane = -1;
    double previous_s = 0.0, worst = 0.0;
    for (size_t k = 0; k < n; ++k) {
      const Point2& c = centers[k];
      const int lane = lane_at[k];
      double along = 0.0;
      if (lane >= 0) along = scoring::Path(map.lanes[lane].centerline).Project(c);
      if (lane >= 0 && lane == previous_lane) step_m[k] = along - previous_s;
      previous_lane = lane;
      previous_s = along;
      double sum = 0.0;
      for (int j = std::max(0, static_cast<int>(k) - window); j <= static_cast<int>(k); ++j)
        sum += step_m[j];
      worst = std::min(worst, sum);
    }
    const double against_m = -worst;
    s.driving_direction_compliance = against_m < kDirectionFullM   ? 1.0
                                     : against_m < kDirectionHalfM ? 0.5
                                                                   : 0.0;
  }

  // TTC: at every step, the ego and the agents ahead of it (or beside it while it straddles lanes,
  // leaves the road or is in an intersection) projected at constant speed; a hit within 0.95 s, or
  // an at-fault collision at that step, fails it. Agents that touched the ego are ignored after.
  {
    std::set<int> at_fault_steps;
    for (const CollisionEvent& e : events)
      if (e.at_fault) at_fault_steps.insert(e.step);
    std::set<std::string> collided;
    size_t next_event = 0;
    const int lookahead_steps = static_cast<int>(std::ceil(kTtcBoundS / dt - 1e-9)) - 1;  // 9
    for (size_t k = 0; k < n && k < trace.agents.size() && s.ttc_within_bound > 0.0; ++k) {
      while (next_event < events.size() && events[next_event].step <= static_cast<int>(k)) {
        collided.insert(events[next_event++].agent_id);
      }
      if (at_fault_steps.count(static_cast<int>(k))) {
        s.ttc_within_bound = 0.0;
        break;
      }
      const scoring::SimState& e = trace.ego[k];
      const double speed = std::hypot(e.vx_mps, e.vy_mps);
      if (speed <= kTtcMinSpeedMps) continue;
      const Pose2 X = PoseOf(e);
      const std::array<Point2, 4> ego_now = scoring::EgoCorners(X, vehicle);
      bool flags_known = false;
      bool lateral_relevant = false;
      for (const AgentBox& a : trace.agents[k]) {
        if (collided.count(a.id)) continue;
        const double bearing = scoring::BearingDeg(X, {a.X_W_center.x, a.X_W_center.y});
        if (bearing >= kAheadDeg) {
          if (bearing > kBehindDeg) continue;
          if (!flags_known) {
            const scoring::EgoAreaFlags f = scoring::ClassifyEgoArea(index, map, ego_now);
            lateral_relevant =
                f.multiple_lanes || f.non_drivable || index.intersections.AnyContains({X.x, X.y});
            flags_known = true;
          }
          if (!lateral_relevant) continue;
        }
        for (int j = 1; j <= lookahead_steps; ++j) {
          const double t = j * dt;
          const Pose2 X_ahead{X.x + speed * t * std::cos(X.yaw_rad),
                              X.y + speed * t * std::sin(X.yaw_rad), X.yaw_rad};
          AgentBox moved = a;
          moved.X_W_center.x += a.velocity_world_mps.x * t;
          moved.X_W_center.y += a.velocity_world_mps.y * t;
          if (scoring::QuadsOverlap(scoring::EgoCorners(X_ahead, vehicle), moved.CornersWorld())) {
            s.ttc_within_bound = 0.0;
            break;
          }
        }
        if (s.ttc_within_bound == 0.0) break;
      }
    }
  }

  // Speed limit: the lane under the box center (a connector: the fastest lane into or out of it).
  {
    double overspeed_integral = 0.0;
    for (size_t k = 0; k < n; ++k) {
      const int lane = lane_at[k];
      if (lane < 0) continue;
      const Lane& l = map.lanes[lane];
      double limit = l.speed_limit_mps;
      if (l.is_connector) {
        limit = 0.0;
        for (const auto* ids : {&l.predecessor_ids, &l.successor_ids}) {
          for (const std::string& id : *ids) {
            if (const Lane* o = map.FindLane(id)) limit = std::max(limit, o->speed_limit_mps);
          }
        }
      }
      if (!(limit > 0.0)) continue;
      overspeed_integral +=
          std::max(0.0, std::hypot(trace.ego[k].vx_mps, trace.ego[k].vy_mps) - limit) * dt;
    }
    const double duration_s = (n - 1) * dt;
    if (duration_s > 0.0 && overspeed_integral > 0.0) {
      s.speed_limit_compliance =
          std::max(0.0, 1.0 - overspeed_integral / (kOverspeedScaleMps * duration_s));
    }
  }

  // Comfort: nuPlan's checks (acceleration window 8, jerk window 15, the longitudinal acceleration
  // at the box center) over the whole executed drive.
  s.comfortable = scoring::EvaluateComfort(trace.ego, dt, scoring::ComfortBounds(),
                                           scoring::V2HistoryComfortFilters(
                                               vehicle.RearAxleToCenterM()))
                          .passed
                      ? 1.0
                      : 0.0;

  s.score = s.no_at_fault_collisions * s.drivable_area_compliance * s.making_progress *
            s.driving_direction_compliance *
            (5.0 * s.progress_along_route + 5.0 * s.ttc_within_bound +
             4.0 * s.speed_limit_compliance + 2.0 * s.comfortable) /
            16.0;
  return s;
}

}  // namespace wrft::harness
