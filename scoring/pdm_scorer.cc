// PDMS metrics. Per proposal: ego boxes and map flags per step, then NC, TTC, DAC, DDC, comfort and
// raw progress; EP normalisation and the final PDMS are separate steps over a compared set.
#include "scoring/pdm_scorer.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cmath>

#include "scoring/geometry2.h"
#include "scoring/trajectory_sim.h"

namespace wrft::scoring {

namespace {

constexpr double kBoxHeightM = 2.0;  // collision boxes are extruded to this common height

double Deg(double rad) { return rad * 180.0 / kPi; }

struct EgoBox {
  Pose2 X_W_center;
  std::array<Point2, 4> corners;  // FL, RL, RR, FR
};

EgoBox MakeEgoBox(const Pose2& X_W_rear_axle, const VehicleParams& v) {
  const Pose2 X_W_center = X_W_rear_axle * Pose2{v.RearAxleToCenterM(), 0.0, 0.0};
  return {X_W_center, BoxCorners(X_W_center, v.HalfLengthM(), v.HalfWidthM())};
}

fcl::Transform3d PlanarTransform(const Pose2& X) {
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.linear() = Eigen::AngleAxisd(X.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(X.x, X.y, 0.0);
  return T;
}

// Angle in degrees, [0, 180], between the heading and the direction from `from` to `to`.
double BearingDeg(const Pose2& from, const Point2& to) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  if (dx == 0.0 && dy == 0.0) return 0.0;
  return Deg(std::abs(WrapAngle(std::atan2(dy, dx) - from.yaw_rad)));
}

}  // namespace

// Agent boxes per 10 Hz step, with FCL shapes and bounding radii for a cheap broad phase.
struct PdmScorer::AgentGeometry {
  struct AtStep {
    int agent;
    Pose2 X_W_center;
    std::array<Point2, 4> corners;
  };
  std::vector<std::vector<AtStep>> steps;         // [step] -> present agents
  std::vector<std::shared_ptr<fcl::Boxd>> boxes;  // [agent]
  std::vector<double> radius_m;                   // [agent] half diagonal
  std::vector<bool> stopped_or_static;            // [agent] NC rule 2
  std::vector<bool> is_static;                    // [agent]
};

PdmScorer::PdmScorer(const ScoringScene& scene, const ScorerConfig& config)
    : scene_(scene), config_(config), agents_(std::make_unique<AgentGeometry>()) {
  config_.ValidateOrThrow();
  index_ = BuildMapIndex(scene_.map, scene_.route);
  centerline_ =
      FindCenterline(scene_.map, scene_.route, scene_.ego.X_W_rear_axle, index_, config_.vehicle);

  AgentGeometry& g = *agents_;
  const size_t n = scene_.agents.size();
  g.boxes.resize(n);
  g.radius_m.resize(n);
  g.stopped_or_static.resize(n);
  g.is_static.resize(n);
  size_t max_steps = 0;
  for (const AgentTrack& a : scene_.agents) max_steps = std::max(max_steps, a.steps.size());
  g.steps.resize(max_steps);
  for (size_t i = 0; i < n; ++i) {
    const AgentTrack& a = scene_.agents[i];
    g.boxes[i] = std::make_shared<fcl::Boxd>(a.length_m, a.width_m, kBoxHeightM);
    g.radius_m[i] = 0.5 * std::hypot(a.length_m, a.width_m);
    g.is_static[i] = IsStaticClass(a.cls);
    double first_speed = 0.0;
    for (const auto& s : a.steps) {
      if (s) {
        first_speed = std::hypot(s->velocity_world_mps.x, s->velocity_world_mps.y);
        break;
      }
    }
    g.stopped_or_static[i] = g.is_static[i] || first_speed <= config_.stopped_speed_mps;
    for (size_t k = 0; k < a.steps.size(); ++k) {
      if (!a.steps[k]) continue;
      g.steps[k].push_back({static_cast<int>(i), a.steps[k]->X_W_center,
                            BoxCorners(a.steps[k]->X_W_center, 0.5 * a.length_m, 0.5 * a.width_m)});
    }
  }
}

PdmScorer::~PdmScorer() = default;

ProposalScore PdmScorer::EvaluateStates(std::vector<SimState> states) const {
  const VehicleParams& veh = config_.vehicle;
  const AgentGeometry& g = *agents_;
  const int T = static_cast<int>(states.size());
  ProposalScore out;
  out.ep = 1.0;

  // Ego boxes and per-step map flags.
  std::vector<EgoBox> ego(T);
  std::vector<char> multiple_lanes(T), non_drivable(T), oncoming(T), in_intersection(T);
  std::vector<int> lanes_scratch;
  for (int t = 0; t < T; ++t) {
    const Pose2 X{states[t].x_m, states[t].y_m, states[t].heading_rad};
    ego[t] = MakeEgoBox(X, veh);
    lanes_scratch.clear();
    bool all_in_one = false;
    std::vector<int> first_corner_lanes;
    for (int c = 0; c < 4; ++c) {
      std::vector<int> here;
      index_.lanes.Containing(ego[t].corners[c], &here);
      if (c == 0) first_corner_lanes = here;
      for (int l : here) {
        if (std::find(lanes_scratch.begin(), lanes_scratch.end(), l) == lanes_scratch.end()) {
          lanes_scratch.push_back(l);
        }
      }
      if (!index_.drivable.AnyContains(ego[t].corners[c])) non_drivable[t] = 1;
    }
    // A single lane polygon holding all four corners.
    for (int l : first_corner_lanes) {
      const std::vector<Point2>& ring = scene_.map.lanes[l].polygon.ring;
      all_in_one = all_in_one || (PointStrictlyInside(ring, ego[t].corners[1]) &&
                                  PointStrictlyInside(ring, ego[t].corners[2]) &&
                                  PointStrictlyInside(ring, ego[t].corners[3]));
    }
    multiple_lanes[t] = lanes_scratch.size() > 1 && !all_in_one;
    const Point2 center{ego[t].X_W_center.x, ego[t].X_W_center.y};
    oncoming[t] = !index_.route_lanes.AnyContains(center);
    in_intersection[t] = index_.intersections.AnyContains({X.x, X.y});
    if (non_drivable[t] && out.off_road_step < 0) out.off_road_step = t;
  }

  const fcl::CollisionRequestd request;
  const fcl::Boxd ego_shape(veh.LengthM(), veh.width_m, kBoxHeightM);
  const double ego_radius = 0.5 * std::hypot(veh.LengthM(), veh.width_m);
  auto collides = [&](const Pose2& X_W_ego_center, const AgentGeometry::AtStep& a) {
    const double dx = X_W_ego_center.x - a.X_W_center.x, dy = X_W_ego_center.y - a.X_W_center.y;
    const double reach = ego_radius + g.radius_m[a.agent];
    if (dx * dx + dy * dy > reach * reach) return false;
    fcl::CollisionResultd result;
    fcl::collide(&ego_shape, PlanarTransform(X_W_ego_center), g.boxes[a.agent].get(),
                 PlanarTransform(a.X_W_center), request, result);
    return result.isCollision();
  };

  // NC: first match of the at-fault rules, in time order.
  std::vector<char> ignored(scene_.agents.size(), 0);
  out.nc = 1.0;
  const int agent_steps = static_cast<int>(g.steps.size());
  for (int t = 0; t < T && t < agent_steps; ++t) {
    const double ego_speed = std::hypot(states[t].vx_mps, states[t].vy_mps);
    const Pose2 X_rear{states[t].x_m, states[t].y_m, states[t].heading_rad};
    for (const AgentGeometry::AtStep& a : g.steps[t]) {
      if (ignored[a.agent]) continue;  // at-fault agents are classified again each step
      if (!collides(ego[t].X_W_center, a)) continue;
      bool fault = false;
      if (ego_speed <= config_.stopped_speed_mps) {
        fault = false;  // 1. stopped ego
      } else if (g.stopped_or_static[a.agent]) {
        fault = true;  // 2. stopped or static agent
      } else if (BearingDeg(X_rear, {a.X_W_center.x, a.X_W_center.y}) >
                 config_.rear_collision_angle_deg) {
        fault = false;  // 3. hit from behind
      } else if (SegmentIntersectsQuad(ego[t].corners[0], ego[t].corners[3], a.corners)) {
        fault = true;  // 4. front bumper
      } else {
        fault = multiple_lanes[t] || non_drivable[t];  // 5. lateral
      }
      if (!fault) {
        ignored[a.agent] = 1;
        continue;
      }
      const double score = g.is_static[a.agent] ? config_.static_collision_score : 0.0;
      if (out.collision_step < 0) {
        out.collision_step = t;
        out.collision_agent_id = scene_.agents[a.agent].id;
      }
      out.nc = std::min(out.nc, score);
    }
  }

  // TTC: the ego box moved ahead by lookahead * speed against the agents at that time. TTC keeps
  // its own ignore set, starting empty: NAVSIM v1.1 gives each metric its own copy of the
  // (initially empty) collided-track set, so NC's not-at-fault agents still count here.
  out.ttc = 1.0;
  std::vector<char> ttc_ignored(scene_.agents.size(), 0);
  for (int t = 0; t < T && out.ttc > 0.0; ++t) {
    const double speed = std::hypot(states[t].vx_mps, states[t].vy_mps);
    if (speed < config_.ttc_min_ego_speed_mps) continue;
    const Pose2 X_rear{states[t].x_m, states[t].y_m, states[t].heading_rad};
    for (double lookahead_s : config_.ttc_lookaheads_s) {
      const int idx = t + static_cast<int>(std::lround(lookahead_s / config_.dt_s));
      if (idx >= agent_steps) continue;
      const double d = lookahead_s * speed;
      const Pose2 X_center_ahead{ego[t].X_W_center.x + d * std::cos(X_rear.yaw_rad),
                                 ego[t].X_W_center.y + d * std::sin(X_rear.yaw_rad),
                                 X_rear.yaw_rad};
      for (const AgentGeometry::AtStep& a : g.steps[idx]) {
        if (ttc_ignored[a.agent]) continue;
        if (!collides(X_center_ahead, a)) continue;
        const double bearing = BearingDeg(X_rear, {a.X_W_center.x, a.X_W_center.y});
        const bool ahead = bearing < config_.ttc_ahead_angle_deg;
        const bool lateral_relevant = bearing <= config_.rear_collision_angle_deg &&
                                      (multiple_lanes[t] || non_drivable[t] || in_intersection[t]);
        if (ahead || lateral_relevant) {
          out.ttc = 0.0;
          out.ttc_violation_step = t;
          break;
        }
        ttc_ignored[a.agent] = 1;
      }
      if (out.ttc == 0.0) break;
    }
  }

  // DAC and DDC.
  out.dac = out.off_road_step < 0 ? 1.0 : 0.0;
  const int window = static_cast<int>(std::lround(config_.ddc_window_s / config_.dt_s));
  std::vector<double> oncoming_progress(T, 0.0);
  double worst_m = 0.0;
  for (int t = 0; t < T; ++t) {
    if (t > 0 && oncoming[t]) {
      oncoming_progress[t] = std::hypot(ego[t].X_W_center.x - ego[t - 1].X_W_center.x,
                                        ego[t].X_W_center.y - ego[t - 1].X_W_center.y);
    }
    double sum = 0.0;
    for (int k = std::max(0, t - window); k <= t; ++k) sum += oncoming_progress[k];
    worst_m = std::max(worst_m, sum);
  }
  out.ddc = worst_m < config_.ddc_full_m ? 1.0 : worst_m < config_.ddc_half_m ? 0.5 : 0.0;

  out.comfort_detail = EvaluateComfort(states, config_.dt_s, config_.comfort);
  out.comfort = out.comfort_detail.passed ? 1.0 : 0.0;

  const Pose2& c0 = ego.front().X_W_center;
  const Pose2& c1 = ego.back().X_W_center;
  out.progress_m = std::max(
      0.0, centerline_.path.Project({c1.x, c1.y}) - centerline_.path.Project({c0.x, c0.y}));
  out.pdms = CombinePdms(out);
  out.states = std::move(states);
  return out;
}

ProposalScore PdmScorer::EvaluatePlan(const Trajectory& traj_ego) const {
  std::string why = traj_ego.Validate(2);
  if (why.empty() && !(traj_ego[0].t_s > 0.0)) {
    why = "first pose time " + std::to_string(traj_ego[0].t_s) + " s must be after 0";
  }
  if (!why.empty()) {
    ProposalScore invalid;
    invalid.valid = false;
    invalid.invalid_reason = why;
    return invalid;
  }
  std::vector<SimState> states = SimulatePlan(scene_.ego, traj_ego, config_.num_states,
                                              config_.dt_s, config_.vehicle, config_.lqr);
  for (const SimState& s : states) {
    for (double f : SimStateFields(s)) {
      if (!std::isfinite(f)) {
        ProposalScore invalid;
        invalid.valid = false;
        invalid.invalid_reason = "simulation of the plan diverged (non-finite state)";
        return invalid;
      }
    }
  }
  return EvaluateStates(std::move(states));
}

double PdmScorer::CombinePdms(const ProposalScore& s) const {
  if (!s.valid) return 0.0;
  const ScorerConfig& c = config_;
  const double weighted = c.weight_ep * s.ep + c.weight_ttc * s.ttc + c.weight_comfort * s.comfort +
                          c.weight_ddc * s.ddc;
  return s.nc * s.dac * weighted / (c.weight_ep + c.weight_ttc + c.weight_comfort + c.weight_ddc);
}

namespace {
// NAVSIM's EP: progress over the best of the compared set when that best exceeds the threshold,
// else 1 for every proposal that neither collided at fault nor left the road.
double EgoProgressScore(const ProposalScore& p, double best_masked_m, double threshold_m) {
  const double mask = p.valid ? p.nc * p.dac : 0.0;
  if (best_masked_m > threshold_m) return p.progress_m * mask / best_masked_m;
  return mask == 0.0 ? 0.0 : 1.0;
}
double MaskedProgress(const ProposalScore& p) {
  return p.valid ? p.progress_m * p.nc * p.dac : 0.0;
}
}  // namespace

void PdmScorer::NormaliseProgress(std::vector<ProposalScore>* proposals) const {
  double best_m = 0.0;
  for (const ProposalScore& p : *proposals) best_m = std::max(best_m, MaskedProgress(p));
  for (ProposalScore& p : *proposals) {
    p.ep = EgoProgressScore(p, best_m, config_.progress_threshold_m);
    p.pdms = CombinePdms(p);
  }
}

std::vector<ProposalScore> PdmScorer::ScorePlans(const ProposalScore& reference,
                                                 const std::vector<Trajectory>& plans_ego) const {
  std::vector<ProposalScore> out;
  out.reserve(plans_ego.size());
  for (const Trajectory& plan : plans_ego) {
    ProposalScore s = EvaluatePlan(plan);
    const double best_m = std::max(MaskedProgress(reference), MaskedProgress(s));
    s.ep = EgoProgressScore(s, best_m, config_.progress_threshold_m);
    s.pdms = CombinePdms(s);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace wrft::scoring
