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

// The spacing PDM-Closed draws its paths at (NAVSIM's maps: 2-30 cm between points).
constexpr double kPdmPathSpacingM = 0.25;
// Half the secant its points' headings follow: smooth through a polyline's corners over 2 m.
constexpr double kPdmPathTangentHalfWindowM = 1.0;

struct Forecast {
  size_t track;  // index into the scene's agents
  Pose2 X_W_center0;
  // NAVSIM's forecast velocity: the speed along the agent's heading (turned round when its
  // velocity points backwards), not its velocity vector.
  Point2 velocity_world_mps;
  double speed_mps;  // |velocity|; 0 for a static object
  double half_length_m, half_width_m;
};

// Current agents within the radius of the ego's box centre, nearest first, at most the per-class
// limits. An agent whose box already overlaps the ego's at planning time counts towards the
// limits and is then left out, as NAVSIM's PDM-Closed puts it on its ignore list (its
// observation's collided tracks: no NC, no TTC, no lead).
std::vector<Forecast> ForecastAgents(const ScoringScene& scene, const PdmClosedParams& p,
                                     const VehicleParams& vehicle) {
  struct Candidate {
    double distance_m;
    size_t index;
  };
  std::vector<Candidate> candidates;
  const Pose2& X = scene.ego.X_W_rear_axle;
  const Point2 centre = X * Point2{vehicle.RearAxleToCenterM(), 0.0};
  const std::array<Point2, 4> ego_box = EgoCorners(X, vehicle);
  for (size_t i = 0; i < scene.agents.size(); ++i) {
    const AgentTrack& a = scene.agents[i];
    if (a.steps.empty() || !a.steps[0]) continue;
    const double d =
        std::hypot(a.steps[0]->X_W_center.x - centre.x, a.steps[0]->X_W_center.y - centre.y);
    if (d > p.forecast_radius_m) continue;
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
    if (QuadsOverlap(ego_box, BoxCorners(s.X_W_center, 0.5 * a.length_m, 0.5 * a.width_m))) {
      continue;
    }
    const bool is_static = IsStaticClass(a.cls);
    const double speed =
        is_static ? 0.0 : std::hypot(s.velocity_world_mps.x, s.velocity_world_mps.y);
    double heading = s.X_W_center.yaw_rad;
    if (speed > 0.0 &&
        std::abs(WrapAngle(heading - std::atan2(s.velocity_world_mps.y, s.velocity_world_mps.x))) >=
            0.5 * kPi) {
      heading = WrapAngle(heading + kPi);
    }
    out.push_back({c.index, s.X_W_center,
                   Point2{speed * std::cos(heading), speed * std::sin(heading)}, speed,
                   0.5 * a.length_m, 0.5 * a.width_m});
  }
  return out;
}

// A red light PDM-Closed stops for: the polygon of an on-route lane behind a red signal.
struct RedLight {
  const std::vector<Point2>* ring;
  Point2 centroid;
};

// Area centroid of a simple polygon (its vertex mean when the area is 0).
Point2 RingCentroid(const std::vector<Point2>& ring) {
  double a2 = 0.0, cx = 0.0, cy = 0.0, mx = 0.0, my = 0.0;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const double c = ring[j].x * ring[i].y - ring[i].x * ring[j].y;
    a2 += c;
    cx += (ring[j].x + ring[i].x) * c;
    cy += (ring[j].y + ring[i].y) * c;
    mx += ring[i].x;
    my += ring[i].y;
  }
  if (a2 == 0.0) return {mx / ring.size(), my / ring.size()};
  return {cx / (3.0 * a2), cy / (3.0 * a2)};
}

// What blocks a path at one time: an agent's box or a red light's polygon, with the progress of
// its centroid along the path (NAVSIM's ahead test).
struct PathObstacle {
  std::array<Point2, 4> box;
  const std::vector<Point2>* ring = nullptr;  // set for a red light
  double s_center_m = 0.0;
  double speed_mps = 0.0;
  double yaw_rad = 0.0;
};

// NAVSIM's driving corridor: the path's states from the ego's progress on it as far as the
// fastest proposal drives over the output horizon (Path::Substring, NAVSIM's: only the states in
// that range when there are two), grown by half the ego's width (round ends here, square in
// NAVSIM's Shapely buffer).
struct Corridor {
  std::vector<Point2> centre;
  double half_width_m;
};

// The box (centre, half diagonal) touches the corridor; segments farther from the centre than
// the half diagonal and the half width are skipped unread.
bool InCorridor(const Corridor& c, const std::array<Point2, 4>& box, const Point2& centre,
                double half_diagonal_m) {
  for (size_t i = 0; i + 1 < c.centre.size(); ++i) {
    const Point2& a = c.centre[i];
    const Point2& b = c.centre[i + 1];
    if (PointSegmentDistance(centre, a, b) > half_diagonal_m + c.half_width_m) continue;
    if (QuadsDistance({a, b, b, a}, box) <= c.half_width_m) return true;
  }
  return false;
}

bool InCorridor(const Corridor& c, const std::vector<Point2>& ring) {
  for (size_t i = 0; i + 1 < c.centre.size(); ++i) {
    const Point2& a = c.centre[i];
    const Point2& b = c.centre[i + 1];
    if (QuadRingDistance({a, b, b, a}, ring) <= c.half_width_m) return true;
  }
  return false;
}

// Obstacles in the corridor of `path` at time t_s: forecast agents, and the red lights found in
// the corridor once per path (`red_lights_in_corridor`; they do not move).
std::vector<PathObstacle> ObstaclesOnPath(const Path& path, const Corridor& corridor,
                                          const std::vector<Forecast>& agents,
                                          const std::vector<PathObstacle>& red_lights_in_corridor,
                                          double t_s) {
  std::vector<PathObstacle> out;
  for (const Forecast& f : agents) {
    const Pose2 X{f.X_W_center0.x + f.velocity_world_mps.x * t_s,
                  f.X_W_center0.y + f.velocity_world_mps.y * t_s, f.X_W_center0.yaw_rad};
    const std::array<Point2, 4> box = BoxCorners(X, f.half_length_m, f.half_width_m);
    const double half_diagonal = std::hypot(f.half_length_m, f.half_width_m);
    if (!InCorridor(corridor, box, {X.x, X.y}, half_diagonal)) continue;
    PathObstacle o;
    o.box = box;
    o.s_center_m = path.Project({X.x, X.y});
    o.speed_mps = f.speed_mps;
    o.yaw_rad = X.yaw_rad;
    out.push_back(o);
  }
  out.insert(out.end(), red_lights_in_corridor.begin(), red_lights_in_corridor.end());
  return out;
}

// PDM-Closed's observation as tracks for its scorer: each forecast agent at constant velocity
// (heading held) over steps 0 .. steps, as NAVSIM's PDM-Closed sees the world.
std::vector<AgentTrack> ForecastTracks(const ScoringScene& scene,
                                       const std::vector<Forecast>& agents, int steps,
                                       double dt_s) {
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

// NAVSIM's leading-agent entry: the lead's progress along the path, its speed along the ego's
// heading and a length subtracted from the gap. The IDM's gap is progress - the ego's progress -
// rear_length, so between lead updates it shrinks as the ego drives on.
struct Lead {
  double progress_m = 0.0;
  double speed_mps = 0.0;
  double rear_length_m = 0.0;
};

// Sets `lead` (NAVSIM's one entry, shared in turn by the proposals on a path at one update, so a
// field this one does not set keeps what the proposal before set) for an ego at progress
// s_prev_m on `path`: the nearest obstacle ahead by the distance between boxes, or the path's
// end.
void UpdateLead(const std::vector<PathObstacle>& obstacles, const Path& path, double s_prev_m,
                const VehicleParams& veh, Lead* lead) {
  const Pose2 X_prev = path.InterpolatedPoseAt(s_prev_m);
  const std::array<Point2, 4> ego_box = EgoCorners(X_prev, veh);
  const PathObstacle* nearest = nullptr;
  double nearest_m = std::numeric_limits<double>::infinity();
  for (const PathObstacle& o : obstacles) {
    if (o.s_center_m <= s_prev_m) continue;
    const double d = o.ring ? QuadRingDistance(ego_box, *o.ring) : QuadsDistance(ego_box, o.box);
    if (d < nearest_m) nearest_m = d, nearest = &o;
  }
  if (nearest) {
    lead->progress_m = s_prev_m + nearest_m;
    if (!nearest->ring) {
      lead->speed_mps = nearest->speed_mps * std::cos(WrapAngle(nearest->yaw_rad - X_prev.yaw_rad));
    }
  } else {
    lead->progress_m = path.LengthM();
    lead->rear_length_m = veh.HalfLengthM();
  }
}

double IdmAccel(double v, double v_target, double gap_m, double lead_speed_mps,
                const IdmParams& p) {
  // As NAVSIM's batch IDM: no floor on the dynamic part of the desired gap (a faster lead shrinks
  // it below min_gap), and none on the speed, which may turn slightly negative when braking hard
  // to a stop (std::pow of a negative speed is NAVSIM's for its integer exponent).
  const double free_road = 1.0 - std::pow(v / v_target, p.exponent);
  const double dv = v - lead_speed_mps;
  const double desired_gap = p.min_gap_m + v * p.headway_s +
                             v * dv / (2.0 * std::sqrt(p.accel_max_mps2 * p.decel_max_mps2));
  const double gap = std::max(gap_m, p.min_gap_m);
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
  const int centre = BestProposal(
      proposals, score, [&](size_t i) { return params.lateral_offsets_m[i / speeds] == 0.0; });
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

  // NAVSIM's red lights: the polygons of on-route lanes behind a red signal, less one the ego's
  // box lies wholly inside now (its observation's collided list).
  std::vector<RedLight> red_lights;
  const std::array<Point2, 4> ego_box0 = EgoCorners(scene.ego.X_W_rear_axle, veh);
  for (const std::string& lane_id : scene.route.lane_ids) {
    if (std::find(scene.red_light_lane_ids.begin(), scene.red_light_lane_ids.end(), lane_id) ==
        scene.red_light_lane_ids.end()) {
      continue;
    }
    const Lane* lane = scene.map.FindLane(lane_id);
    if (!lane || lane->polygon.ring.size() < 3) continue;
    if (QuadWithinRing(ego_box0, lane->polygon.ring)) continue;
    red_lights.push_back({&lane->polygon.ring, RingCentroid(lane->polygon.ring)});
  }

  const Pose2& X_ego = scene.ego.X_W_rear_axle;
  const double v_ego = scene.ego.velocity_body_mps.x;
  const int steps = std::max(params.proposal_steps, params.output_steps);
  const double dt = params.dt_s;

  if (params.lateral_offsets_m.empty() || params.speed_fractions.empty()) {
    throw std::invalid_argument(
        "PlanPdmClosed: lateral_offsets_m and speed_fractions must each "
        "hold at least one value (NAVSIM's: {0, -1, 1} m, 5 speeds)");
  }
  PdmClosedPlan plan;
  std::vector<std::vector<double>>& progress = plan.progress_m;  // [proposal] -> s, steps 0..steps
  std::vector<const Path*> proposal_path;
  const size_t speeds = params.speed_fractions.size();
  const double v_fastest_mps =
      limit * *std::max_element(params.speed_fractions.begin(), params.speed_fractions.end());
  // NAVSIM's paths are nuPlan's discrete paths, drawn every 2-30 cm, on which its heading
  // interpolation only smooths and its corridor's substring ends within a point of the exact
  // range. Lanes here may run 50 m between points, so the centerline is drawn at that density
  // where the proposals and the corridor can reach (arc lengths unchanged) before NAVSIM's
  // headings, offsets and substring apply.
  const double s_ego = centerline.path.Project({X_ego.x, X_ego.y});
  const double reach_m = (std::max(std::abs(v_ego), std::abs(v_fastest_mps)) +
                          params.idm.accel_max_mps2 * steps * dt) *
                             steps * dt +
                         20.0;
  const Path dense = centerline.path.Densified(kPdmPathSpacingM, s_ego - 20.0, s_ego + reach_m,
                                               kPdmPathTangentHalfWindowM);
  std::vector<Path> paths;
  paths.reserve(params.lateral_offsets_m.size());
  for (double offset : params.lateral_offsets_m) {
    paths.push_back(offset == 0.0 ? dense : dense.Offset(offset));
  }
  for (const Path& path : paths) {
    const double s0 = path.Project({X_ego.x, X_ego.y});
    const double s_end = s0 + std::abs(v_fastest_mps) * params.output_steps * dt;
    const Corridor corridor{Path::WithoutCollinearPoints(path.Substring(s0, s_end)),
                            veh.HalfWidthM()};
    std::vector<PathObstacle> red_lights_in_corridor;
    for (const RedLight& r : red_lights) {
      if (!InCorridor(corridor, *r.ring)) continue;
      PathObstacle o;
      o.ring = r.ring;
      o.s_center_m = path.Project(r.centroid);
      red_lights_in_corridor.push_back(o);
    }
    // The proposals on one path advance together, step by step, as NAVSIM's batch does: at a
    // lead update they take the one lead entry in turn, slowest first.
    std::vector<std::vector<double>> s(speeds, std::vector<double>(steps + 1, s0));
    std::vector<std::vector<double>> v(speeds, std::vector<double>(steps + 1, v_ego));
    std::vector<Lead> leads(speeds);  // NAVSIM's lead array starts zeroed
    for (int t = 1; t <= steps; ++t) {
      const bool quirk_step = params.navsim_quirks && t == 1;
      if (!quirk_step && (t % params.lead_update_every_steps == 0 || t == 1)) {
        const int at = t == 1 ? 0 : t;
        const std::vector<PathObstacle> obstacles =
            ObstaclesOnPath(path, corridor, agents, red_lights_in_corridor, (at - at % 2) * dt);
        Lead shared;
        for (size_t k = 0; k < speeds; ++k) {
          // Past the proposals' horizon NAVSIM extends the chosen proposal alone: its own entry.
          if (t > params.proposal_steps) shared = Lead{};
          UpdateLead(obstacles, path, s[k][t - 1], veh, &shared);
          leads[k] = shared;
        }
      }
      for (size_t k = 0; k < speeds; ++k) {
        const double v_target = params.speed_fractions[k] * limit;
        const double gap = leads[k].progress_m - s[k][t - 1] - leads[k].rear_length_m;
        const double a = IdmAccel(v[k][t - 1], v_target, gap, leads[k].speed_mps, params.idm);
        s[k][t] = s[k][t - 1] + v[k][t - 1] * dt;
        v[k][t] = v[k][t - 1] + a * dt;
      }
    }
    for (size_t k = 0; k < speeds; ++k) {
      progress.push_back(std::move(s[k]));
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
    for (int t = 0; t < n_ref; ++t)
      reference[t] = proposal_path[i]->InterpolatedPoseAt(progress[i][t]);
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
      const Pose2 X_E =
          WorldToEgo(X_ego, proposal_path[chosen]->InterpolatedPoseAt(progress[chosen][t]));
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
