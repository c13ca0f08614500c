// PDMS metrics. Per proposal: ego boxes and map flags per step, then NC, TTC, DAC, DDC, comfort and
// raw progress; EP normalisation and the final PDMS are separate steps over a compared set.
#include "scoring/pdm_scorer.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "scoring/epdms.h"
#include "scoring/geometry2.h"
#include "scoring/trajectory_sim.h"

namespace wrft::scoring {

namespace {

constexpr double kBoxHeightM = 2.0;  // collision boxes are extruded to this common height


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

std::unique_ptr<PdmScorer::AgentGeometry> PdmScorer::BuildAgentGeometry(
    const std::vector<AgentTrack>& tracks) const {
  auto geometry = std::make_unique<AgentGeometry>();
  AgentGeometry& g = *geometry;
  const size_t n = tracks.size();
  g.boxes.resize(n);
  g.radius_m.resize(n);
  g.stopped_or_static.resize(n);
  g.is_static.resize(n);
  size_t max_steps = 0;
  for (const AgentTrack& a : tracks) max_steps = std::max(max_steps, a.steps.size());
  g.steps.resize(max_steps);
  for (size_t i = 0; i < n; ++i) {
    const AgentTrack& a = tracks[i];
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
  return geometry;
}

PdmScorer::PdmScorer(const ScoringScene& scene, const ScorerConfig& config)
    : scene_(scene), config_(config), tracks_(&scene.agents) {
  config_.ValidateOrThrow();
  index_ = std::make_shared<const MapIndex>(BuildMapIndex(scene_.map, scene_.route));
  centerline_ =
      FindCenterline(scene_.map, scene_.route, scene_.ego.X_W_rear_axle, *index_, config_.vehicle);
  agents_ = BuildAgentGeometry(*tracks_);
  if (config_.epdms) {
    history_states_ = HistoryStates(scene_.ego_history, config_.history_dt_s);
    const std::vector<std::vector<std::string>> frames =
        scene_.red_light_lane_ids_per_frame.empty()
            ? std::vector<std::vector<std::string>>{scene_.red_light_lane_ids}
            : scene_.red_light_lane_ids_per_frame;
    // As NAVSIM's observation: only red connectors on the ego's route count (its
    // route_lane_dict); the red connector of a crossing movement the ego drives over on green is
    // no violation.
    const std::set<std::string> on_route(scene_.route.lane_ids.begin(),
                                         scene_.route.lane_ids.end());
    for (const std::vector<std::string>& ids : frames) {
      std::vector<const std::vector<Point2>*> rings;
      for (const std::string& id : ids) {
        if (on_route.count(id) == 0) continue;
        if (const Lane* lane = scene_.map.FindLane(id)) rings.push_back(&lane->polygon.ring);
      }
      red_rings_per_frame_.push_back(std::move(rings));
    }
  }
}

void PdmScorer::EvaluateExtended(const std::vector<Pose2>& centers,
                                 const std::vector<std::array<Point2, 4>>& corners,
                                 const std::vector<char>& oncoming,
                                 const std::vector<char>& center_in_intersection,
                                 ProposalScore* out) const {
  const ScorerConfig& c = config_;
  ExtendedScores& v2 = out->v2;
  v2.computed = true;
  const int T = static_cast<int>(centers.size());
  v2.nc = out->nc;
  v2.dac = out->dac;
  // TTC over steps whose furthest lookahead stays inside the horizon.
  v2.ttc = out->ttc_violation_step >= 0 &&
                   out->ttc_violation_step + c.ttc_v2_last_lookahead_steps <= T - 1
               ? 0.0
               : 1.0;
  // DDC: oncoming displacement, none counted while the center is inside an intersection.
  const int window = static_cast<int>(std::lround(c.ddc_window_s / c.dt_s));
  std::vector<double> step_m(T, 0.0);
  double worst_m = 0.0;
  for (int t = 0; t < T; ++t) {
    if (t > 0 && oncoming[t] && !center_in_intersection[t]) {
      step_m[t] = std::hypot(centers[t].x - centers[t - 1].x, centers[t].y - centers[t - 1].y);
    }
    double sum = 0.0;
    for (int k = std::max(0, t - window); k <= t; ++k) sum += step_m[k];
    worst_m = std::max(worst_m, sum);
  }
  v2.ddc = worst_m < c.ddc_full_m ? 1.0 : worst_m < c.ddc_half_m ? 0.5 : 0.0;
  // TLC: the red set of step k is that of 0.5 s frame k / 5 (the last frame held).
  v2.tlc = 1.0;
  const int steps_per_frame = std::max(1, static_cast<int>(std::lround(0.5 / c.dt_s)));
  for (int t = 0; t < T && v2.tlc > 0.0 && !red_rings_per_frame_.empty(); ++t) {
    const size_t frame = std::min<size_t>(t / steps_per_frame, red_rings_per_frame_.size() - 1);
    for (const std::vector<Point2>* ring : red_rings_per_frame_[frame]) {
      if (QuadTouchesRing(corners[t], *ring)) {
        v2.tlc = 0.0;
        v2.red_light_step = t;
        break;
      }
    }
  }
  // LK: consecutive samples farther than the bound from the centerline; intersection samples
  // neither count nor reset.
  v2.lk = 1.0;
  const int lk_samples = static_cast<int>(std::ceil(c.lane_keeping_max_s / c.dt_s - 1e-9));
  int run = 0;
  for (int t = 0; t < T && !centerline_.path.empty(); ++t) {
    if (center_in_intersection[t]) continue;
    const double d = std::abs(centerline_.path.LateralOffset({centers[t].x, centers[t].y}));
    run = d > c.lane_keeping_max_m ? run + 1 : 0;
    if (run >= lk_samples) {
      v2.lk = 0.0;
      v2.lane_departure_step = t;
      break;
    }
  }
  v2.history_comfort = HistoryComfort(history_states_, out->states, c);
  v2.hc = v2.history_comfort.passed ? 1.0 : 0.0;
  v2.ep = 1.0;
  v2.epdms = CombineEpdms(*out);
}

PdmScorer::PdmScorer(const PdmScorer& base, std::vector<AgentTrack> agents)
    : scene_(base.scene_),
      config_(base.config_),
      index_(base.index_),
      centerline_(base.centerline_),
      owned_tracks_(std::make_unique<std::vector<AgentTrack>>(std::move(agents))),
      // As NAVSIM's PDM-Closed scores its own proposals: without the ego's history (HC 1), and
      // with the signals of now held over the horizon (its observation is updated once).
      history_states_(),
      red_rings_per_frame_() {
  if (!base.red_rings_per_frame_.empty())
    red_rings_per_frame_.push_back(base.red_rings_per_frame_.front());
  tracks_ = owned_tracks_.get();
  agents_ = BuildAgentGeometry(*tracks_);
}

std::unique_ptr<PdmScorer> PdmScorer::WithAgents(std::vector<AgentTrack> agents) const {
  return std::unique_ptr<PdmScorer>(new PdmScorer(*this, std::move(agents)));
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
  std::vector<char> multiple_lanes(T), non_drivable(T), oncoming(T), in_intersection(T),
      center_in_intersection(T);
  for (int t = 0; t < T; ++t) {
    const Pose2 X{states[t].x_m, states[t].y_m, states[t].heading_rad};
    ego[t] = MakeEgoBox(X, veh);
    const EgoAreaFlags flags = ClassifyEgoArea(*index_, scene_.map, ego[t].corners);
    multiple_lanes[t] = flags.multiple_lanes;
    non_drivable[t] = flags.non_drivable;
    const Point2 center{ego[t].X_W_center.x, ego[t].X_W_center.y};
    oncoming[t] = !index_->route_lanes.AnyContains(center);
    in_intersection[t] = index_->intersections.AnyContains({X.x, X.y});
    if (config_.epdms) center_in_intersection[t] = index_->intersections.AnyContains(center);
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
  std::vector<char> ignored(tracks_->size(), 0);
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
        out.collision_agent_id = (*tracks_)[a.agent].id;
      }
      out.nc = std::min(out.nc, score);
    }
  }

  // TTC: the ego box moved ahead by lookahead * speed against the agents at that time. TTC keeps
  // its own ignore set, starting empty: NAVSIM v1.1 gives each metric its own copy of the
  // (initially empty) collided-track set, so NC's not-at-fault agents still count here.
  out.ttc = 1.0;
  std::vector<char> ttc_ignored(tracks_->size(), 0);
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
  if (config_.epdms) {
    std::vector<Pose2> centers(T);
    std::vector<std::array<Point2, 4>> corners(T);
    for (int t = 0; t < T; ++t) {
      centers[t] = ego[t].X_W_center;
      corners[t] = ego[t].corners;
    }
    EvaluateExtended(centers, corners, oncoming, center_in_intersection, &out);
  }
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

double PdmScorer::EpdmsMultiplier(const ProposalScore& s) const {
  return s.valid ? s.v2.nc * s.v2.dac * s.v2.ddc * s.v2.tlc : 0.0;
}

double PdmScorer::CombineEpdms(const ProposalScore& s) const {
  if (!s.valid) return 0.0;
  const ScorerConfig& c = config_;
  double weighted = c.epdms_weight_ep * s.v2.ep + c.epdms_weight_ttc * s.v2.ttc +
                    c.epdms_weight_lk * s.v2.lk + c.epdms_weight_hc * s.v2.hc;
  double total = c.epdms_weight_ep + c.epdms_weight_ttc + c.epdms_weight_lk + c.epdms_weight_hc;
  if (!std::isnan(s.v2.ec)) {
    weighted += c.epdms_weight_ec * s.v2.ec;
    total += c.epdms_weight_ec;
  }
  return EpdmsMultiplier(s) * weighted / total;
}

namespace {
// v2.2's EP: raw progress (not masked) over the best masked progress of the compared set, capped
// at 1, when that best exceeds the threshold; otherwise 1 for every proposal.
double EgoProgressScoreV2(const ProposalScore& p, double best_masked_m, double threshold_m) {
  if (!p.valid) return 0.0;
  if (best_masked_m > threshold_m) return std::min(1.0, p.progress_m / best_masked_m);
  return 1.0;
}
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
  double best_m = 0.0, best_v2_m = 0.0;
  for (const ProposalScore& p : *proposals) {
    best_m = std::max(best_m, MaskedProgress(p));
    if (config_.epdms) best_v2_m = std::max(best_v2_m, p.progress_m * EpdmsMultiplier(p));
  }
  for (ProposalScore& p : *proposals) {
    p.ep = EgoProgressScore(p, best_m, config_.progress_threshold_m);
    p.pdms = CombinePdms(p);
    if (config_.epdms) {
      p.v2.ep = EgoProgressScoreV2(p, best_v2_m, config_.progress_threshold_m);
      p.v2.epdms = CombineEpdms(p);
    }
  }
}

std::vector<ProposalScore> PdmScorer::ScorePlans(const ProposalScore& reference,
                                                 const std::vector<Trajectory>& plans_ego,
                                                 const ProposalScore* reference_v2) const {
  const ProposalScore& ref_v2 = reference_v2 ? *reference_v2 : reference;
  std::vector<ProposalScore> out;
  out.reserve(plans_ego.size());
  for (const Trajectory& plan : plans_ego) {
    ProposalScore s = EvaluatePlan(plan);
    const double best_m = std::max(MaskedProgress(reference), MaskedProgress(s));
    s.ep = EgoProgressScore(s, best_m, config_.progress_threshold_m);
    s.pdms = CombinePdms(s);
    if (config_.epdms) {
      const double best_v2_m = std::max(ref_v2.progress_m * EpdmsMultiplier(ref_v2),
                                        s.progress_m * EpdmsMultiplier(s));
      s.v2.ep = EgoProgressScoreV2(s, best_v2_m, config_.progress_threshold_m);
      s.v2.epdms = CombineEpdms(s);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace wrft::scoring
