// PDM-Closed proposals: forecast, lead finding per path, IDM rollouts, scoring and choice.
#include "scoring/pdm_closed.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "scoring/geometry2.h"
#include "scoring/trajectory_sim.h"

namespace wrft::scoring {

namespace {

struct Forecast {
  size_t track;  // index into the scene's agents
  Pose2 X_W_center0;
  Point2 velocity_world_mps;
  double half_length_m, half_width_m;
  bool is_static;
};

// Current agents within the radius, nearest first, at most the per-class limits. An agent whose
// box already overlaps the ego's at planning time is left out, as NAVSIM's PDM-Closed puts it on
// its ignore list (its observation's collided tracks: no NC, no TTC, no lead).
std::vector<Forecast> ForecastAgents(const ScoringScene& scene, const PdmClosedParams& p,
                                     const VehicleParams& vehicle) {
  struct Candidate {
    double distance_m;
    size_t index;
  };
  std::vector<Candidate> candidates;
  const Pose2& X = scene.ego.X_W_rear_axle;
  const std::array<Point2, 4> ego_box = EgoCorners(X, vehicle);
  for (size_t i = 0; i < scene.agents.size(); ++i) {
    const AgentTrack& a = scene.agents[i];
    if (a.steps.empty() || !a.steps[0]) continue;
    const double d = std::hypot(a.steps[0]->X_W_center.x - X.x, a.steps[0]->X_W_center.y - X.y);
    if (d > p.forecast_radius_m) continue;
    if (QuadsOverlap(ego_box,
                     BoxCorners(a.steps[0]->X_W_center, 0.5 * a.length_m, 0.5 * a.width_m))) {
      continue;
    }
    candidates.push_back({d, i});
  }
  std::stable_sort(
      candidates.begin(), candidates.end(),
      [](const Candidate& a, const Candidate& b) { return a.distance_m < b.distance_m; });
  int vehicles = 0, pedestrians = 0, bicycles = 0, statics = 0;
  std::vector<Forecast> out;
  for (const Candidate& c : candidates) {
    const AgentTrack& a = scene.agents[c.index];
    int* count = &vehicles;
    int limit = p.max_vehicles;
    if (a.cls == AgentClass::kPedestrian) count = &pedestrians, limit = p.max_pedestrians;
    if (a.cls == AgentClass::kBicycle) count = &bicycles, limit = p.max_bicycles;
    if (IsStaticClass(a.cls)) count = &statics, limit = p.max_static_objects;
    if (*count >= limit) continue;
    ++*count;
    const AgentSample& s = *a.steps[0];
    const bool is_static = IsStaticClass(a.cls);
    out.push_back({c.index, s.X_W_center, is_static ? Point2{0.0, 0.0} : s.velocity_world_mps,
                   0.5 * a.length_m, 0.5 * a.width_m, is_static});
  }
  return out;
}

// What an agent at one time is to a path: where it is along it and whether it blocks it.
struct PathObstacle {
  double s_rear_m;  // arc length of its nearest extent along the path
  double s_center_m;
  double speed_along_mps;
};

// Obstacles on `path` at time t_s: forecast agents overlapping a corridor of the ego's width,
// and the starts of red-light lanes on the centerline.
std::vector<PathObstacle> ObstaclesOnPath(const Path& path, const std::vector<Forecast>& agents,
                                          const std::vector<double>& red_light_s, double t_s,
                                          double ego_half_width_m) {
  std::vector<PathObstacle> out;
  for (const Forecast& f : agents) {
    const Point2 c{f.X_W_center0.x + f.velocity_world_mps.x * t_s,
                   f.X_W_center0.y + f.velocity_world_mps.y * t_s};
    const double s = path.Project(c);
    const double lateral = path.LateralOffset(c);
    const double h = path.PoseAt(s).yaw_rad;
    const double rel = f.X_W_center0.yaw_rad - h;
    const double half_across =
        std::abs(f.half_length_m * std::sin(rel)) + std::abs(f.half_width_m * std::cos(rel));
    if (std::abs(lateral) - half_across >= ego_half_width_m) continue;
    const double half_along =
        std::abs(f.half_length_m * std::cos(rel)) + std::abs(f.half_width_m * std::sin(rel));
    const double v_along =
        f.velocity_world_mps.x * std::cos(h) + f.velocity_world_mps.y * std::sin(h);
    out.push_back({s - half_along, s, f.is_static ? 0.0 : v_along});
  }
  for (double s : red_light_s) out.push_back({s, s, 0.0});
  return out;
}

// PDM-Closed's observation as tracks for its scorer: each forecast agent at constant velocity
// (heading held) over steps 0 .. steps, as NAVSIM's PDM-Closed sees the world.
std::vector<AgentTrack> ForecastTracks(const ScoringScene& scene, const std::vector<Forecast>& agents,
                                       int steps, double dt_s) {
  std::vector<AgentTrack> out;
  out.reserve(agents.size());
  for (const Forecast& f : agents) {
    const AgentTrack& a = scene.agents[f.track];
    AgentTrack t{a.id, a.cls, a.length_m, a.width_m, {}};
    t.steps.reserve(steps + 1);
    for (int k = 0; k <= steps; ++k) {
      // NAVSIM's PDM-Closed forecasts every second step and reads step k from step k - k % 2.
      const double time = (k - k % 2) * dt_s;
      AgentSample s;
      s.X_W_center = {f.X_W_center0.x + f.velocity_world_mps.x * time,
                      f.X_W_center0.y + f.velocity_world_mps.y * time, f.X_W_center0.yaw_rad};
      s.velocity_world_mps = f.velocity_world_mps;
      t.steps.push_back(s);
    }
    out.push_back(std::move(t));
  }
  return out;
}

struct Lead {
  double gap_m;
  double speed_mps;
};

Lead FindLead(const std::vector<PathObstacle>& obstacles, double s_rear_axle_m,
              double path_length_m, const VehicleParams& veh) {
  const double s_front = s_rear_axle_m + veh.front_length_m;
  // Nothing ahead: the end of the path.
  Lead lead{path_length_m - s_front, 0.0};
  for (const PathObstacle& o : obstacles) {
    if (o.s_center_m <= s_rear_axle_m) continue;
    const double gap = o.s_rear_m - s_front;
    if (gap < lead.gap_m) lead = {gap, o.speed_along_mps};
  }
  return lead;
}

double IdmAccel(double v, double v_target, const Lead& lead, const IdmParams& p) {
  // As NAVSIM's batch IDM: no floor on the dynamic part of the desired gap (a faster lead shrinks
  // it below min_gap). Speeds stay >= 0 because the rollout floors them (see PlanPdmClosed).
  const double free_road = 1.0 - std::pow(v / v_target, p.exponent);
  const double dv = v - lead.speed_mps;
  const double desired_gap = p.min_gap_m + v * p.headway_s +
                             v * dv / (2.0 * std::sqrt(p.accel_max_mps2 * p.decel_max_mps2));
  const double gap = std::max(lead.gap_m, p.min_gap_m);
  const double a = p.accel_max_mps2 * (free_road - (desired_gap / gap) * (desired_gap / gap));
  return std::clamp(a, -p.decel_max_mps2, p.accel_max_mps2);
}

// The first proposal with the highest score among those `keep` admits (by index); -1: none.
template <typename Score, typename Keep>
int BestProposal(const std::vector<ProposalScore>& proposals, Score score, Keep keep) {
  int best = -1;
  for (size_t i = 0; i < proposals.size(); ++i) {
    if (!keep(i)) continue;
    if (best < 0 || score(proposals[i]) > score(proposals[best])) best = static_cast<int>(i);
  }
  return best;
}

// NAVSIM's choice, the argmax of `score`. With params.centerline_margin > 0 the best centerline
// proposal takes over where it trails by at most the margin at no cost in the multiplicative
// terms (`multiplier`: never a collision or an off-road plan for a few hundredths of PDMS).
// Proposals are path-major (offset, then speed): proposal i lies on offset i / speeds.
template <typename Score, typename Multiplier>
int ChooseProposal(const std::vector<ProposalScore>& proposals, const PdmClosedParams& params,
                   Score score, Multiplier multiplier) {
  const int best = BestProposal(proposals, score, [](size_t) { return true; });
  if (params.centerline_margin <= 0.0) return best;
  const size_t speeds = params.speed_fractions.size();
  const int centre = BestProposal(proposals, score, [&](size_t i) {
    return params.lateral_offsets_m[i / speeds] == 0.0;
  });
  if (centre >= 0 &&
      score(proposals[best]) - score(proposals[centre]) <= params.centerline_margin &&
      multiplier(proposals[centre]) >= multiplier(proposals[best])) {
    return centre;
  }
  return best;
}

}  // namespace

PdmClosedPlan PlanPdmClosed(const PdmScorer& scorer, const PdmClosedParams& params) {
  const ScoringScene& scene = scorer.scene();
  const VehicleParams& veh = scorer.config().vehicle;
  const Centerline& centerline = scorer.centerline();
  const std::vector<Forecast> agents = ForecastAgents(scene, params, veh);
  double limit = centerline.speed_limit_mps;
  if (!std::isfinite(limit) || limit <= 0.0) limit = params.fallback_speed_limit_mps;

  std::vector<double> red_light_s;
  for (const std::string& lane_id : centerline.lane_ids) {
    if (std::find(scene.red_light_lane_ids.begin(), scene.red_light_lane_ids.end(), lane_id) ==
        scene.red_light_lane_ids.end()) {
      continue;
    }
    const Lane* lane = scene.map.FindLane(lane_id);
    if (lane) red_light_s.push_back(centerline.path.Project(lane->centerline.front()));
  }

  const Pose2& X_ego = scene.ego.X_W_rear_axle;
  const double v_ego = scene.ego.velocity_body_mps.x;
  const int steps = std::max(params.proposal_steps, params.output_steps);
  const double dt = params.dt_s;

  if (params.lateral_offsets_m.empty() || params.speed_fractions.empty()) {
    throw std::invalid_argument("PlanPdmClosed: lateral_offsets_m and speed_fractions must each "
                                "hold at least one value (NAVSIM's: {0, -1, 1} m, 5 speeds)");
  }
  PdmClosedPlan plan;
  std::vector<std::vector<double>> progress;  // [proposal] -> s at steps 0..steps
  std::vector<const Path*> proposal_path;
  std::vector<Path> paths;
  paths.reserve(params.lateral_offsets_m.size());
  for (double offset : params.lateral_offsets_m) {
    paths.push_back(offset == 0.0 ? centerline.path : centerline.path.Offset(offset));
  }
  for (const Path& path : paths) {
    // Obstacles per lead-update time, shared by the five speeds on this path.
    std::vector<std::vector<PathObstacle>> obstacles(steps + 1);
    for (int t = 0; t <= steps; t += params.lead_update_every_steps) {
      obstacles[t] = ObstaclesOnPath(path, agents, red_light_s, t * dt, veh.HalfWidthM());
    }
    const double s0 = path.Project({X_ego.x, X_ego.y});
    for (double fraction : params.speed_fractions) {
      const double v_target = fraction * limit;
      std::vector<double> s(steps + 1), v(steps + 1);
      s[0] = s0;
      v[0] = v_ego;
      Lead lead{0.0, 0.0};  // NAVSIM's zeroed lead array
      for (int t = 1; t <= steps; ++t) {
        const bool quirk_step = params.navsim_quirks && t == 1;
        const int update = t - t % params.lead_update_every_steps;
        if (!quirk_step && (t % params.lead_update_every_steps == 0 || t == 1)) {
          lead = FindLead(obstacles[t == 1 ? 0 : update], s[t - 1], path.LengthM(), veh);
        }
        const double a = IdmAccel(v[t - 1], v_target, lead, params.idm);
        s[t] = s[t - 1] + v[t - 1] * dt;
        // wrft floors the speed at 0 so a proposal never reverses (NAVSIM does not).
        v[t] = std::max(0.0, v[t - 1] + a * dt);
      }
      progress.push_back(std::move(s));
      proposal_path.push_back(&path);
    }
  }

  // Execute the 4 s proposals and score them against PDM-Closed's own forecast (never the
  // scene's futures, which a real planner does not have); EP is normalised among them.
  // The forecast runs 10 steps past the proposals, or as far as the output when that is longer
  // (NAVSIM's observation), so the TTC look-aheads from the last states find agents to test.
  const std::unique_ptr<PdmScorer> own = scorer.WithAgents(
      ForecastTracks(scene, agents, std::max(params.proposal_steps + 10, params.output_steps), dt));
  const int n_ref = params.proposal_steps + 1;
  if (n_ref != scorer.config().num_states || dt != scorer.config().dt_s) {
    throw std::invalid_argument(
        "PlanPdmClosed: proposal_steps + 1 = " + std::to_string(n_ref) + " states at " +
        std::to_string(dt) + " s must be the scorer's num_states (" +
        std::to_string(scorer.config().num_states) + ") at its dt_s (" +
        std::to_string(scorer.config().dt_s) + " s): the EP reference is a proposal's states");
  }
  for (size_t i = 0; i < progress.size(); ++i) {
    std::vector<Pose2> reference(n_ref);
    for (int t = 0; t < n_ref; ++t) reference[t] = proposal_path[i]->PoseAt(progress[i][t]);
    if (!params.navsim_quirks) reference[0] = X_ego;
    std::vector<SimState> states =
        TrackReference(InitialSimState(scene.ego), reference, dt, veh, scorer.config().lqr);
    plan.proposals.push_back(own->EvaluateStates(std::move(states)));
  }
  own->NormaliseProgress(&plan.proposals);
  plan.chosen = ChooseProposal(
      plan.proposals, params, [](const ProposalScore& p) { return p.pdms; },
      [](const ProposalScore& p) { return p.nc * p.dac; });
  plan.chosen_v2 = ChooseProposal(
      plan.proposals, params, [](const ProposalScore& p) { return p.v2.epdms; },
      [](const ProposalScore& p) { return p.v2.nc * p.v2.dac * p.v2.ddc * p.v2.tlc; });

  auto output = [&](int chosen) {
    std::vector<TrajectoryPoint> points;
    for (int t = 1; t <= params.output_steps; ++t) {
      const Pose2 X_E = WorldToEgo(X_ego, proposal_path[chosen]->PoseAt(progress[chosen][t]));
      points.push_back({t * dt, X_E.x, X_E.y, X_E.yaw_rad});
    }
    return Trajectory(std::move(points));
  };
  // The chosen proposals' own tracked states (their reference starting on the path, where
  // NAVSIM's proposal states start, with navsim_quirks), scored by the scene's own scorer (its
  // futures): the EP references. A policy's plan, PDM-Closed's as a policy too, is tracked from
  // the ego pose instead (PdmScorer::EvaluatePlan).
  auto reference_score = [&](int chosen) {
    return scorer.EvaluateStates(plan.proposals[chosen].states);
  };
  plan.traj_ego = output(plan.chosen);
  plan.reference = reference_score(plan.chosen);
  if (scorer.config().epdms) {
    plan.traj_ego_v2 = plan.chosen_v2 == plan.chosen ? plan.traj_ego : output(plan.chosen_v2);
    plan.reference_v2 =
        plan.chosen_v2 == plan.chosen ? plan.reference : reference_score(plan.chosen_v2);
  }
  return plan;
}

}  // namespace wrft::scoring
