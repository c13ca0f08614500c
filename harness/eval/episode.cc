// The episode loop, per-window scoring and the episode metrics.
#include "harness/eval/episode.h"

#include "core/policy_contract_error.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "harness/sim/agent_futures.h"
#include "harness/eval/frame_images.h"
#include "harness/eval/report.h"
#include "harness/eval/what_if.h"
#include "harness/sim/world.h"
#include "scoring/centerline.h"
#include "scoring/epdms.h"
#include "scoring/geometry2.h"
#include "scoring/map_index.h"
#include "scoring/pdm_closed.h"
#include "scoring/scene_json.h"
#include "scoring/trajectory_sim.h"

namespace wrft::harness {

namespace {

// One renderer per process, its static scene rebuilt when the network changes. Never destroyed:
// Mesa registers its own exit handlers when the first context is made, after this function's
// statics, so they run first at exit, and a renderer destroyed after them crashed inside
// libOSMesa (SIGSEGV after `wrft rft` had written its checkpoint, 1 run in 6 on 2026-12-21).
// The origin the static scene was built about comes with it, so that each frame's dynamic mesh
// is built about the same one without another pass over the map.
struct ProcessScene {
  render::Renderer* renderer = nullptr;
  Point2 origin;
};
const ProcessScene& ProcessRenderer(const Map& map, const std::string& network, uint64_t seed) {
  static ProcessScene scene{render::MakeRenderer().release(), {}};
  static std::string loaded;
  const std::string key = network + "#" + std::to_string(seed);
  if (loaded != key) {
    render::StaticSceneParams params;
    params.seed = seed;
    const render::Mesh mesh = render::BuildStaticMesh(map, params);
    scene.renderer->SetStaticScene(mesh);
    scene.origin = {mesh.origin_x_m, mesh.origin_y_m};
    loaded = key;
  }
  return scene;
}

// Smallest time (s, at 0.1 s, up to `horizon_s`) at which the ego and an agent, both holding
// their current velocity, would overlap; horizon_s when none would.
double TimeToCollision(const EgoState& ego, const std::vector<AgentBox>& agents,
                       const scoring::VehicleParams& v, double horizon_s) {
  const double speed = ego.velocity_body_mps.x;
  double best = horizon_s;
  for (const AgentBox& a : agents) {
    const double dx = a.X_W_center.x - ego.X_W_rear_axle.x,
                 dy = a.X_W_center.y - ego.X_W_rear_axle.y;
    if (dx * dx + dy * dy > 60.0 * 60.0) continue;
    for (double t = 0.0; t < best; t += 0.1) {
      const Pose2 X_ego = ego.X_W_rear_axle * Pose2{speed * t, 0.0, 0.0};
      AgentBox moved = a;
      moved.X_W_center.x += a.velocity_world_mps.x * t;
      moved.X_W_center.y += a.velocity_world_mps.y * t;
      if (scoring::QuadsOverlap(scoring::EgoCorners(X_ego, v), moved.CornersWorld())) {
        best = t;
        break;
      }
    }
  }
  return best;
}

// SUMO's logged ego has no yaw rate or steering: estimated from the log as a vehicle's sensors
// would give them on the smooth road the polyline stands for. SUMO moves its vehicles along
// piecewise-linear lane shapes, so its heading jumps at every shape point; a central difference
// over +-0.5 s spans those kinks. Steering is the bicycle's for that yaw rate.
void FillDynamicsFromLog(std::vector<EgoState>* log, const scoring::VehicleParams& vehicle) {
  std::vector<EgoState>& e = *log;
  const int n = static_cast<int>(e.size()), half = 5;
  if (n < 2) return;
  auto yaw_rate = [&](int k) {
    const int a = std::max(0, k - half), b = std::min(n - 1, k + half);
    return b > a ? WrapAngle(e[b].X_W_rear_axle.yaw_rad - e[a].X_W_rear_axle.yaw_rad) /
                       (0.1 * (b - a))
                 : 0.0;
  };
  std::vector<double> rate(n);
  for (int k = 0; k < n; ++k) rate[k] = yaw_rate(k);
  for (int k = 0; k < n; ++k) {
    const int a = std::max(0, k - half), b = std::min(n - 1, k + half);
    e[k].yaw_rate_radps = rate[k];
    e[k].yaw_accel_radps2 = b > a ? (rate[b] - rate[a]) / (0.1 * (b - a)) : 0.0;
    const double v = e[k].velocity_body_mps.x;
    e[k].steering_angle_rad = v > 0.5 ? std::atan(vehicle.wheel_base_m * rate[k] / v) : 0.0;
  }
}

// Debugging aid: with WRFT_DUMP_SCENES=DIR, every window's scene and plan, ready for `wrft score`
// (DIR is created, or one clear error: never a silent run that writes nothing).
void DumpSceneIfAsked(const std::string& scenario, int window, const scoring::ScoringScene& scene,
                      const PolicyPlan& policy_plan) {
  const char* dump = std::getenv("WRFT_DUMP_SCENES");
  if (!dump) return;
  std::error_code ec;
  std::filesystem::create_directories(dump, ec);
  if (!std::filesystem::is_directory(dump)) {
    throw std::runtime_error(std::string("WRFT_DUMP_SCENES='") + dump +
                             "': cannot create that folder");
  }
  const std::string stem = std::string(dump) + "/" + scenario + "_" + std::to_string(window);
  std::ofstream(stem + ".scene.json") << scoring::SceneToJson(scene);
  nlohmann::json pj;
  for (const TrajectoryPoint& p : policy_plan.traj_ego.points()) {
    pj["points"].push_back({p.t_s, p.x_m, p.y_m, p.yaw_rad});
  }
  for (const Point2& p : policy_plan.path_ego) pj["path"].push_back({p.x, p.y});  // spatial path
  if (policy_plan.lead) {  // WorldRFT's lead head
    pj["lead"] = {{"probability", policy_plan.lead->probability},
                  {"gap_m", policy_plan.lead->gap_m},
                  {"speed_mps", policy_plan.lead->speed_mps}};
  }
  std::ofstream(stem + ".plan.json") << pj.dump();
}

// The lane connectors behind a red light (not yellow, not unknown) in one signal snapshot.
std::vector<std::string> RedLanes(const std::vector<TrafficLightLink>& lights) {
  std::vector<std::string> out;
  for (const TrafficLightLink& l : lights) {
    if (l.state == 'r' || l.state == 'R') out.push_back(l.connector_lane_id);
  }
  return out;
}

// The red sets of the 0.5 s frames 0 .. 8 from step k of a per-step signal log (clamped to it).
std::vector<std::vector<std::string>> RedLanesPerFrame(
    const std::vector<std::vector<TrafficLightLink>>& lights, int k) {
  std::vector<std::vector<std::string>> out;
  for (int f = 0; f <= 8 && !lights.empty(); ++f) {
    out.push_back(RedLanes(lights[std::min<size_t>(k + 5 * f, lights.size() - 1)]));
  }
  return out;
}

// EPDMS's ego history at step k of a per-step ego log: the states at -1.5, -1.0, -0.5 and 0 s
// (those inside the log), timed from the log's start.
std::vector<EgoState> EgoHistory(const std::vector<EgoState>& log, int k) {
  std::vector<EgoState> out;
  for (int back = 15; back >= 0; back -= 5) {
    if (k - back < 0) continue;
    EgoState e = log[k - back];
    e.time_s = 0.1 * (k - back);
    out.push_back(e);
  }
  return out;
}

// EC against the previous window's simulated plan, then the EPDMS with it.
void AddExtendedComfort(const scoring::PdmScorer& scorer,
                        const std::vector<scoring::SimState>& previous_states, double gap_s,
                        scoring::ProposalScore* score) {
  if (!scorer.config().epdms || !score->valid) return;
  score->v2.ec = scoring::TwoFrameExtendedComfort(score->states, previous_states, gap_s,
                                                  scorer.config());
  score->v2.epdms = scorer.CombineEpdms(*score);
}

// Executed states when a plan is invalid: brake to a stop at 3 m/s^2, straight ahead.
Trajectory BrakingPlan(double speed_mps) {
  std::vector<TrajectoryPoint> pts;
  double x = 0.0, v = speed_mps;
  for (int i = 1; i <= 40; ++i) {
    const double v_next = std::max(0.0, v - 0.3);
    x += 0.5 * (v + v_next) * 0.1;
    v = v_next;
    if (i % 5 == 0) pts.push_back({0.1 * i, x, 0.0, 0.0});
  }
  return Trajectory(std::move(pts));
}

// Adds a scored window: the episode's window counters, and whether it is now the worst window
// (the caller then keeps that window's picture inputs).
bool AddWindow(WindowResult&& w, EpisodeResult* r) {
  if (w.score.nc < 1.0) ++r->at_fault_collisions;
  if (w.score.valid && w.score.comfort == 0.0) ++r->comfort_violations;
  const bool worst = r->worst_window < 0 || w.score.pdms < r->windows[r->worst_window].score.pdms;
  if (worst) r->worst_window = w.window;
  r->windows.push_back(std::move(w));
  return worst;
}

// Below this body-frame speed the ego counts as reversing (m/s): the tracker's own stops settle
// within a few centimetres per second of zero.
constexpr double kReversingSpeedMps = -0.1;

// One executed 0.1 s step of the ego: off-road and reversing time, box overlaps, time to collision.
void AddExecutedStep(const EgoState& ego, const std::vector<AgentBox>& agents,
                     const scoring::MapIndex& index, const scoring::VehicleParams& vehicle,
                     double* ttc_min, EpisodeResult* r) {
  const auto corners = scoring::EgoCorners(ego.X_W_rear_axle, vehicle);
  bool off = false;
  for (const Point2& c : corners) off = off || !index.drivable.AnyContains(c);
  if (off) r->off_road_s += 0.1;
  if (ego.velocity_body_mps.x < kReversingSpeedMps) r->reversing_s += 0.1;
  for (const AgentBox& a : agents) {
    if (scoring::QuadsOverlap(corners, a.CornersWorld())) {
      ++r->executed_collisions;
      break;
    }
  }
  *ttc_min = std::min(*ttc_min, TimeToCollision(ego, agents, vehicle, *ttc_min));
}

// Route completion, minimum TTC, counters and the mean window PDMS once the episode is over.
void FinishEpisode(const scoring::Path& route_path, double s_start, const Pose2& end,
                   double ttc_min, int steps, const World& world, EpisodeResult* r) {
  r->route_completion = route_path.LengthM() - s_start > 1e-6
                            ? std::clamp((route_path.Project({end.x, end.y}) - s_start) /
                                             (route_path.LengthM() - s_start),
                                         0.0, 1.0)
                            : 1.0;
  r->min_ttc_s = ttc_min;
  r->teleports = world.counters().teleports;
  r->simulated_s = 0.1 * steps;
  double sum = 0.0, sum_v2 = 0.0;
  for (const WindowResult& w : r->windows) {
    sum += w.score.pdms;
    sum_v2 += w.score.v2.epdms;
  }
  r->mean_pdms = r->windows.empty() ? 0.0 : sum / r->windows.size();
  r->mean_epdms = r->windows.empty() ? 0.0 : sum_v2 / r->windows.size();
}

// The steps both episode kinds share.

// The scoring scene of an episode's World, before any window: map (lane index built), route.
scoring::ScoringScene EpisodeScene(const std::string& token, const World& world) {
  scoring::ScoringScene scene;
  scene.token = token;
  scene.map = world.map();
  scene.map.IndexLanes();
  scene.route = world.route();
  return scene;
}

// The camera views of `rig` at the ego's pose, with these agents and signals.
render::Frames RenderViews(const World& world, const scenarios::ScenarioSpec& s,
                           const std::vector<AgentBox>& agents,
                           const std::vector<TrafficLightLink>& traffic_lights,
                           const Pose2& X_W_ego, const render::RigSpec& rig) {
  std::vector<render::TrafficLightState> lights;
  for (const TrafficLightLink& l : traffic_lights) lights.push_back({l.connector_lane_id, l.state});
  const ProcessScene& scene = ProcessRenderer(world.map(), s.network_path, s.seed);
  return scene.renderer->Render(
      render::BuildDynamicMesh(agents, lights, world.map(), scene.origin), X_W_ego, rig,
      render::RenderOptions{});
}

// Scores a window's plans against the scene as it is now (its agents the futures): PDM-Closed's
// reference once, then each plan's PDMS, with EPDMS's extended comfort against the previous
// window's simulated plan; the simulated states kept.
class WindowScoring {
 public:
  WindowScoring(const scoring::ScoringScene& scene, const scoring::ScorerConfig& config)
      : scorer_(scene, config), reference_(scoring::PlanPdmClosed(scorer_)) {}
  scoring::ProposalScore Score(const Trajectory& plan_ego,
                               const std::vector<scoring::SimState>& previous_states,
                               double gap_s) const {
    scoring::ProposalScore score =
        scorer_.ScorePlans(reference_.reference, {plan_ego}, &reference_.reference_v2).at(0);
    AddExtendedComfort(scorer_, previous_states, gap_s, &score);
    return score;
  }
  const scoring::PdmScorer& scorer() const { return scorer_; }
  const scoring::ProposalScore& reference() const { return reference_.reference; }

 private:
  scoring::PdmScorer scorer_;
  scoring::PdmClosedPlan reference_;
};

// Adds a scored window to the result; when it is the worst so far, keeps its picture inputs (the
// agents, the plan, and the camera mosaic when views were rendered and keep_mosaic).
void RecordWindow(WindowResult&& w, const std::vector<AgentBox>& agents, const PolicyPlan& plan,
                  const render::Frames* frames, bool keep_mosaic, EpisodeResult* r) {
  if (!AddWindow(std::move(w), r)) return;
  r->worst_agents = agents;
  r->worst_plan = plan;
  r->worst_mosaic_png.clear();
  if (keep_mosaic && frames && !frames->cameras.empty()) {
    std::vector<const render::CameraFrame*> views;
    for (const auto& f : frames->cameras) views.push_back(&f);
    cv::imencode(".png", Mosaic(views), r->worst_mosaic_png);
  }
}

}  // namespace

namespace {

// A logged episode: SUMO drives the ego through the whole scenario (traffic reacts to it, as
// other drivers react to the human in a log). Then every window is scored from the logged state:
// with policy == nullptr (sumo-expert) the plan is the logged next 4 s; otherwise (open-loop,
// NAVSIM's own protocol) the policy plans once from the logged state, and windows are
// independent: the ego never follows the policy.
void RunLoggedEpisode(const scenarios::ScenarioSpec& s, Policy* policy, const EpisodeOptions& opt,
                      EpisodeResult* r) {
  WorldOptions wopt;
  wopt.ego_in_sumo = true;
  wopt.ego_driven_by_sumo = true;
  std::unique_ptr<World> world = World::Open(s, s.seed, wopt);
  std::unique_ptr<SumoGuiViewer> viewer =
      opt.sumo_gui ? SumoGuiViewer::OpenUnlessLost(s, s.seed, wopt, *opt.sumo_gui) : nullptr;
  const scoring::VehicleParams vehicle;
  const scoring::MapIndex index = scoring::BuildMapIndex(world->map(), world->route());
  const int steps = EpisodeSteps(s.duration_s);
  if (viewer) viewer->CatchUp(*world);
  TrafficRecording rec = RecordWorld(*world, steps + 50, [&](const World& w) {
    if (viewer) viewer->CatchUp(w);
  });
  std::vector<EgoState>& ego = rec.ego;
  const std::vector<std::vector<TrafficLightLink>>& lights = rec.traffic_lights;
  const std::vector<DrivingCommand>& commands = rec.commands;
  FillDynamicsFromLog(&ego, vehicle);
  const Pose2 start = ego.front().X_W_rear_axle;
  const scoring::Path route_path =
      scoring::FindCenterline(world->map(), world->route(), start, index, vehicle, 1000).path;
  scoring::ScoringScene scene = EpisodeScene(s.name, *world);
  double ttc_min = 3.0;
  std::vector<scoring::SimState> previous_states;  // the last window's simulated plan (EC)
  for (int k = 0; k < steps; k += 5) {
    // The log ends where SUMO's ego left the network (its route's end): no window after that.
    if (!rec.ego_present[std::min<size_t>(k + 40, rec.ego_present.size() - 1)]) break;
    scene.ego = ego[k];
    scene.agents = FuturesFromRecording(rec, k, 50);
    scene.red_light_lane_ids = RedLanes(lights[k]);
    scene.red_light_lane_ids_per_frame = RedLanesPerFrame(lights, k);
    scene.ego_history = EgoHistory(ego, k);
    std::vector<TrajectoryPoint> pts;
    for (int i = 1; i <= 8; ++i) {
      const Pose2 X_E = WorldToEgo(ego[k].X_W_rear_axle,
                                   ego[std::min<size_t>(k + 5 * i, ego.size() - 1)].X_W_rear_axle);
      pts.push_back({0.5 * i, X_E.x, X_E.y, X_E.yaw_rad});
    }
    PolicyPlan policy_plan{Trajectory(pts), std::nullopt, std::nullopt, {}, std::nullopt};
    render::Frames frames;
    if (policy) {
      Observation obs;
      obs.time_s = 0.1 * k;
      obs.ego = ego[k];
      obs.command = commands[k];
      if (policy->NeedsImages()) {
        frames = RenderViews(*world, s, rec.steps[k], lights[k], ego[k].X_W_rear_axle,
                             *policy->Rig());
        obs.frames = &frames;
      }
      obs.scorer_config = &opt.scorer;  // the ego's vehicle and tracker: not privileged
      if (policy->Privileged()) obs.scene = &scene;
      policy_plan = policy->Plan(obs);
    }
    const WindowScoring scoring(scene, opt.scorer);
    WindowResult w;
    w.window = static_cast<int>(r->windows.size());
    w.time_s = 0.1 * k;
    w.plan_ego = policy_plan.traj_ego;
    DumpSceneIfAsked(s.name, w.window, scene, policy_plan);
    w.score = scoring.Score(w.plan_ego, previous_states, 0.5);
    previous_states = w.score.states;
    if (policy && opt.scorer.epdms) {
      // Open loop: NAVSIM's human filter. The logged drive is the human, scored alone (one
      // proposal, so its EP is 1; no history, so its HC is 1).
      scoring::ProposalScore human = scoring.scorer().EvaluatePlan(Trajectory(pts));
      human.v2.ep = 1.0;
      human.v2.hc = 1.0;
      scoring::ApplyHumanFilter(human, &w.score);
      w.score.v2.epdms = scoring.scorer().CombineEpdms(w.score);
    }
    w.score.states.clear();
    w.X_W_ego = ego[k].X_W_rear_axle;
    const render::Frames* rendered = policy && policy->NeedsImages() ? &frames : nullptr;
    RecordWindow(std::move(w), rec.steps[k], policy_plan, rendered, opt.keep_mosaic, r);
  }
  for (int k = 0; k <= steps; ++k) {
    r->executed_world.push_back(ego[k].X_W_rear_axle);
    if (k > 0) {
      AddExecutedStep(ego[k], rec.steps[k], index, vehicle, &ttc_min, r);
    } else {
      ttc_min = std::min(ttc_min, TimeToCollision(ego[k], rec.steps[k], vehicle, ttc_min));
    }
  }
  FinishEpisode(route_path, route_path.Project({start.x, start.y}), ego[steps].X_W_rear_axle,
                ttc_min, steps, *world, r);
  if (!policy) {
    // SUMO drove the ego: its drive is the episode, and its own expert.
    EpisodeTrace trace;
    for (int k = 0; k <= steps; ++k) {
      trace.ego.push_back(scoring::InitialSimState(ego[k]));
      trace.agents.push_back(rec.steps[k]);
      trace.expert.push_back(ego[k].X_W_rear_axle);
    }
    r->collision_events = FindCollisionEvents(trace, world->map(), index, vehicle);
    r->cls = ScoreClosedLoop(trace, r->collision_events, world->map(), index, route_path, vehicle);
    r->cls_name = s.mode == scenarios::EvalMode::kClosedLoopReactive ? "CLS-R" : "CLS-NR";
  }
}

}  // namespace

namespace {
// Adds the seconds spent in its scope to *total.
class ScopedTimer {
 public:
  explicit ScopedTimer(double* total) : total_(total), t0_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() {
    *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  double* total_;
  std::chrono::steady_clock::time_point t0_;
};
}  // namespace

namespace {

// The state of one closed-loop episode and its named steps: every planning tick is Observe ->
// Plan -> Execute -> Score -> Record, and every 0.1 s step Advance.
class ClosedLoopEpisode final : public PlanForker {
 public:
  ClosedLoopEpisode(const scenarios::ScenarioSpec& s, Policy& policy, const EpisodeOptions& opt,
                    EpisodeResult* r)
      : s_(s), policy_(policy), opt_(opt), r_(*r), reactive_(s.mode == scenarios::EvalMode::kClosedLoopReactive) {
    // Non-reactive: the traffic of the logged drive (SUMO driving the ego, traffic reacting to
    // it), replayed around wrft's ego; it is also the exact future for scoring every window.
    if (!reactive_) recording_ = RecordLoggedDrive(s, s.seed, 5.0);
    // nuPlan compares the ego's progress with the logged drive's (the expert), in both modes.
    for (const EgoState& e : (reactive_ ? RecordLoggedDrive(s, s.seed, 0.0) : recording_).ego)
      trace_.expert.push_back(e.X_W_rear_axle);
    WorldOptions wopt;
    wopt.ego_in_sumo = reactive_;
    world_ = World::Open(s, s.seed, wopt);
    viewer_ = opt.sumo_gui ? SumoGuiViewer::OpenUnlessLost(s, s.seed, wopt, *opt.sumo_gui) : nullptr;
    index_ = scoring::BuildMapIndex(world_->map(), world_->route());
    WorldSnapshot first = world_->Snapshot();  // the start, once (a snapshot queries every agent)
    const Pose2 start = first.ego.X_W_rear_axle;
    route_path_ =
        scoring::FindCenterline(world_->map(), world_->route(), start, index_, vehicle_, 1000).path;
    s_start_ = route_path_.Project({start.x, start.y});
    scene_ = EpisodeScene(s.name, *world_);
    carried_ = scoring::InitialSimState(first.ego);
    r_.executed_world.push_back(start);
    trace_.ego.push_back(carried_);
    if (!reactive_) ReplayLoggedTraffic(&first);
    trace_.agents.push_back(first.agents);
  }

  void Run() {
    const int steps = EpisodeSteps(s_.duration_s);
    const int plan_every = StepsPerWindow(opt_.planning_period_s);
    for (int k = 0; k < steps; ++k) {
      if (k % plan_every == 0) {
        Tick tick;
        Observe(&tick);
        PlanWindow(&tick);
        Execute(&tick);
        Score(&tick);
        Record(k, &tick);
      }
      Advance(executed_[(k % plan_every) + 1]);
    }
    FinishEpisode(route_path_, s_start_, r_.executed_world.back(), ttc_min_, steps, *world_, &r_);
    r_.collision_events = FindCollisionEvents(trace_, world_->map(), index_, vehicle_);
    r_.cls = ScoreClosedLoop(trace_, r_.collision_events, world_->map(), index_, route_path_, vehicle_);
    r_.cls_name = reactive_ ? "CLS-R" : "CLS-NR";
    if (opt_.observer) opt_.observer->OnEpisodeEnd(r_);
  }

 private:
  // What one planning tick carries from step to step.
  struct Tick {
    WorldSnapshot snap;
    Observation obs;
    render::Frames frames, observer_frames;
    PolicyPlan plan;
    WindowResult window;
    scoring::ProposalScore reference;  // the window's EP reference (TickView::reference)
  };

  // The snapshot, the scene's ego, red lights and (non-reactive) recorded futures, the policy's
  // observation and the rendered views (the policy's rig and the observer's).
  void Observe(Tick* t) {
    t->snap = world_->Snapshot();
    if (!reactive_) ReplayLoggedTraffic(&t->snap);
    const WorldSnapshot& snap = t->snap;
    scene_.ego = snap.ego;
    // NAVSIM's dynamic ego fields from the executed vehicle state.
    scene_.ego.yaw_rate_radps = carried_.yaw_rate_radps;
    scene_.ego.yaw_accel_radps2 = carried_.yaw_accel_radps2;
    scene_.ego.steering_angle_rad = carried_.steering_angle_rad;
    t->obs.ego = scene_.ego;
    scene_.red_light_lane_ids = RedLanes(snap.traffic_lights);
    // Non-reactive: the log's signals are the future's; reactive: the fork's (ForkedFutures, in
    // Execute), the current ones until then.
    scene_.red_light_lane_ids_per_frame.clear();
    if (!reactive_) scene_.red_light_lane_ids_per_frame = RedLanesPerFrame(recording_.traffic_lights, k_);
    ego_log_.resize(k_ + 1);
    ego_log_[k_] = snap.ego;
    scene_.ego_history = EgoHistory(ego_log_, k_);
    // Futures for scoring: recorded (non-reactive) or a constant-velocity fork placeholder
    // until the plan is known (reactive, in Execute).
    if (!reactive_) scene_.agents = FuturesFromRecording(recording_, k_, 50);
    t->obs.time_s = snap.time_s;
    t->obs.command = snap.command;
    const render::RigSpec* observer_rig = opt_.observer ? opt_.observer->Rig() : nullptr;
    if (policy_.NeedsImages() || observer_rig) {
      ScopedTimer timer(&r_.render_s);
      if (policy_.NeedsImages()) {
        t->frames = RenderViews(*world_, s_, snap.agents, snap.traffic_lights,
                                snap.ego.X_W_rear_axle, *policy_.Rig());
        t->obs.frames = &t->frames;
      }
      // The observer's rig, unless the policy's frames are already those.
      if (observer_rig && (!policy_.NeedsImages() || policy_.Rig()->source != observer_rig->source ||
                           policy_.Rig()->rig.cameras.front().width_px !=
                               observer_rig->rig.cameras.front().width_px)) {
        t->observer_frames = RenderViews(*world_, s_, snap.agents, snap.traffic_lights,
                                         snap.ego.X_W_rear_axle, *observer_rig);
      }
    }
    if (reactive_) {
      // Privileged policies see the current agents (constant-velocity futures are PDM-Closed's
      // own forecast anyway).
      scene_.agents.clear();
      for (const AgentBox& a : snap.agents) {
        scoring::AgentTrack track{a.id, a.cls, a.length_m, a.width_m, {}};
        track.steps.push_back(scoring::AgentSample{a.X_W_center, a.velocity_world_mps});
        scene_.agents.push_back(track);
      }
    }
    // The vehicle and its tracker are the ego's own, not privileged: every policy sees them.
    t->obs.scorer_config = &opt_.scorer;
    if (policy_.Privileged()) t->obs.scene = &scene_;
  }

  // The policy's plan; it may ask for what-ifs (Fork) meanwhile.
  void PlanWindow(Tick* t) {
    ScopedTimer timer(&r_.policy_s);
    t->obs.forker = this;
    planning_snap_ = &t->snap;
    struct EndPlanning {
      const WorldSnapshot*& snap;
      Observation& obs;
      ~EndPlanning() { snap = nullptr; obs.forker = nullptr; }
    } end{planning_snap_, t->obs};
    t->plan = policy_.Plan(t->obs);
  }

  // The executed motion: the plan through the LQR tracker and bicycle model (an invalid plan is
  // recorded as such and the ego brakes); in reactive mode the fork's futures with the ego on it.
  void Execute(Tick* t) {
    executed_ = ExecutedMotion(t->snap, t->plan.traj_ego);
    if (reactive_) scene_.agents = ForkedFutures(executed_);
  }

  // PDMS of the plan against PDM-Closed's reference, from the scene's futures.
  void Score(Tick* t) {
    const auto scoring_t0 = std::chrono::steady_clock::now();
    DumpSceneIfAsked(s_.name, static_cast<int>(r_.windows.size()), scene_, t->plan);
    WindowResult& w = t->window;
    w.window = static_cast<int>(r_.windows.size());
    w.time_s = t->snap.time_s;
    w.score = ScoreAgainstScene(t->plan.traj_ego, t->snap.time_s, &t->reference);
    previous_states_ = w.score.states;
    previous_time_s_ = t->snap.time_s;
    r_.scoring_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - scoring_t0).count();
    w.score.states.clear();
    w.plan_ego = t->plan.traj_ego;
    w.X_W_ego = t->snap.ego.X_W_rear_axle;
    w.command = t->snap.command;
  }

  // What the ego executes from its current state on `plan_ego` (ego frame at planning time):
  // 41 states, 0.1 s apart, through the LQR tracker and bicycle model; it brakes on an invalid
  // plan. Execution continues the vehicle's own state (steering angle and rates carry over between
  // windows); the scoring simulation starts from the window's ego status (its steering angle and
  // yaw rate carried, the steering rate 0, as NAVSIM's status has none).
  std::vector<scoring::SimState> ExecutedMotion(const WorldSnapshot& snap,
                                                const Trajectory& plan_ego) const {
    const std::string why = plan_ego.Validate(2);
    const std::vector<Pose2> executed_reference = scoring::BuildReferencePoses(
        snap.ego, why.empty() ? plan_ego : BrakingPlan(snap.ego.velocity_body_mps.x), 41, 0.1);
    return scoring::TrackReference(carried_, executed_reference, 0.1, vehicle_, opt_.scorer.lqr);
  }

  // Reactive mode: a fork of SUMO with the ego on `executed` for the 5 s horizon: the agents'
  // futures, and the fork's signals as the scene's red lights per frame (EPDMS's TLC).
  std::vector<scoring::AgentTrack> ForkedFutures(const std::vector<scoring::SimState>& executed) {
    std::vector<std::vector<TrafficLightLink>> lights;
    std::vector<scoring::AgentTrack> tracks = ReactiveFutures(
        *world_,
        [&](double time) {
          const auto& st = executed[std::min<size_t>(executed.size() - 1, std::lround(time / 0.1))];
          return Pose2{st.x_m, st.y_m, st.heading_rad};
        },
        [&](double time) {
          return executed[std::min<size_t>(executed.size() - 1, std::lround(time / 0.1))].vx_mps;
        },
        50, ForkMethod::kProcess, nullptr, &lights);
    scene_.red_light_lane_ids_per_frame = RedLanesPerFrame(lights, 0);
    return tracks;
  }

  // The window score of a plan against scene_ as it is (its agents the futures), with EPDMS's
  // extended comfort against the previous window's plan; the simulated states kept. With
  // `reference`, also PDM-Closed's evaluated plan that EP was normalised against.
  scoring::ProposalScore ScoreAgainstScene(const Trajectory& plan_ego, double time_s,
                                           scoring::ProposalScore* reference = nullptr) const {
    const WindowScoring scoring(scene_, opt_.scorer);
    if (reference) *reference = scoring.reference();
    return scoring.Score(plan_ego, previous_states_, time_s - previous_time_s_);
  }

  // PlanForker: during Plan(), each plan through ExecutedMotion, (reactive) ForkedFutures and
  // ScoreAgainstScene, exactly the path of the plan the policy returns; scene_ restored after.
  std::vector<WhatIf> Fork(const std::vector<Trajectory>& plans_ego) override {
    if (!planning_snap_) {
      throw std::logic_error("a what-if (fork) is possible only while the policy plans a window");
    }
    const WorldSnapshot& snap = *planning_snap_;
    struct RestoreFutures {
      scoring::ScoringScene& scene;
      std::vector<scoring::AgentTrack> agents;
      std::vector<std::vector<std::string>> red_per_frame;
      ~RestoreFutures() {
        scene.agents = std::move(agents);
        scene.red_light_lane_ids_per_frame = std::move(red_per_frame);
      }
    } restore{scene_, scene_.agents, scene_.red_light_lane_ids_per_frame};
    std::vector<WhatIf> out;
    for (const Trajectory& plan : plans_ego) {
      WhatIf w;
      w.executed = ExecutedMotion(snap, plan);
      if (reactive_) scene_.agents = ForkedFutures(w.executed);
      w.futures = scene_.agents;
      w.score = ScoreAgainstScene(plan, snap.time_s);
      out.push_back(std::move(w));
      scene_.agents = restore.agents;
      scene_.red_light_lane_ids_per_frame = restore.red_per_frame;
    }
    return out;
  }

  // The viewer, the video frame, the observer, and the window into the episode result (with the
  // worst window's picture inputs).
  void Record(int k, Tick* t) {
    const WorldSnapshot& snap = t->snap;
    WindowResult& w = t->window;
    if (viewer_) viewer_->ShowPlan(snap.ego.X_W_rear_axle, t->plan.traj_ego);
    if (!opt_.video_path.empty()) WriteVideoFrame(*t);
    if (opt_.observer) {
      TickView tick;
      tick.window = w.window;
      tick.time_s = snap.time_s;
      tick.step = k;
      tick.observation = &t->obs;
      tick.frames = t->observer_frames.cameras.empty() ? t->obs.frames : &t->observer_frames;
      tick.scene = &scene_;
      tick.plan = &t->plan;
      tick.score = &w.score;
      tick.reference = &t->reference;
      tick.route_path = &route_path_;
      opt_.observer->OnTick(tick);
    }
    RecordWindow(std::move(w), snap.agents, t->plan, t->obs.frames ? &t->frames : nullptr,
                 opt_.keep_mosaic, &r_);
  }

  void WriteVideoFrame(const Tick& t) {
    BevInputs bev;
    bev.X_W_ego = t.window.X_W_ego;
    bev.agents = t.snap.agents;
    bev.plan_ego = &t.window.plan_ego;
    bev.policy_plan = &t.plan;
    bev.executed_world = &r_.executed_world;
    std::ostringstream label;
    label << s_.name << "  t " << std::fixed << std::setprecision(1) << t.snap.time_s
          << " s  PDMS " << std::setprecision(3) << t.window.score.pdms;
    bev.label = label.str();
    cv::Mat frame = BevImage(world_->map(), bev);
    if (t.obs.frames) {
      cv::Mat cams = RgbImage(t.frames.stitched.width > 0 ? t.frames.stitched : t.frames.cameras.front());
      cv::resize(cams, cams, cv::Size(frame.cols, std::max(1, cams.rows * frame.cols / cams.cols)));
      cv::vconcat(frame, cams, frame);
    }
    if (!video_.isOpened()) {
      video_.open(opt_.video_path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                  1.0 / opt_.planning_period_s, frame.size());
      if (!video_.isOpened()) throw std::runtime_error("cannot write video " + opt_.video_path);
    }
    video_.write(frame);
  }

  // One 0.1 s step: the ego to its next executed state, SUMO steps, the executed-step metrics.
  void Advance(const scoring::SimState& next) {
    carried_ = next;
    world_->ApplyEgo(Pose2{next.x_m, next.y_m, next.heading_rad}, next.vx_mps, next.ax_mps2);
    WorldSnapshot after;
    {
      ScopedTimer timer(&r_.sumo_s);
      world_->Step();
      after = world_->Snapshot();
    }
    ++k_;
    if (!reactive_) ReplayLoggedTraffic(&after);
    trace_.ego.push_back(next);
    trace_.agents.push_back(after.agents);
    if (viewer_) viewer_->CatchUp(*world_);
    r_.executed_world.push_back(after.ego.X_W_rear_axle);
    AddExecutedStep(after.ego, after.agents, index_, vehicle_, &ttc_min_, &r_);
  }

  // Non-reactive: the agents and signals of step k_ are the log's, not the live SUMO's (which runs
  // without the ego only to keep the ego's bookkeeping).
  void ReplayLoggedTraffic(WorldSnapshot* snap) const {
    const size_t k = std::min<size_t>(k_, recording_.steps.size() - 1);
    snap->agents = recording_.steps[k];
    snap->traffic_lights = recording_.traffic_lights[k];
  }

  const scenarios::ScenarioSpec& s_;
  Policy& policy_;
  const EpisodeOptions& opt_;
  EpisodeResult& r_;
  const bool reactive_;
  TrafficRecording recording_;
  std::unique_ptr<World> world_;
  std::unique_ptr<SumoGuiViewer> viewer_;
  const scoring::VehicleParams vehicle_;
  scoring::MapIndex index_;
  scoring::Path route_path_;
  double s_start_ = 0.0;
  scoring::ScoringScene scene_;
  std::vector<scoring::SimState> executed_;
  scoring::SimState carried_;
  cv::VideoWriter video_;
  double ttc_min_ = 3.0;
  int k_ = 0;  // 0.1 s steps done
  std::vector<EgoState> ego_log_;                   // the executed ego at every step so far
  EpisodeTrace trace_;  // executed states and agents per step, the logged drive (CLS, events)
  std::vector<scoring::SimState> previous_states_;  // the last window's simulated plan (EC)
  double previous_time_s_ = 0.0;
  const WorldSnapshot* planning_snap_ = nullptr;  // during PlanWindow: what-ifs start here
};

}  // namespace

int EpisodeSteps(double duration_s) { return static_cast<int>(std::lround(duration_s / 0.1)); }

int StepsPerWindow(double planning_period_s) {
  return std::max(1, static_cast<int>(std::lround(planning_period_s / 0.1)));
}

int PlanningWindows(double duration_s, double planning_period_s) {
  const int steps = EpisodeSteps(duration_s), every = StepsPerWindow(planning_period_s);
  return (steps + every - 1) / every;
}

EpisodeResult EpisodeResultFor(const scenarios::ScenarioSpec& s, const Policy& policy) {
  EpisodeResult r;
  r.scenario = s.name;
  r.family = s.family;
  r.tags = s.tags;
  r.mode = scenarios::EvalModeName(s.mode);
  r.policy = policy.Name();
  return r;
}

EpisodeResult RunEpisode(const scenarios::ScenarioSpec& s, Policy& policy,
                         const EpisodeOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  EpisodeResult r = EpisodeResultFor(s, policy);
  try {
    if (policy.DrivenBySumo() || s.mode == scenarios::EvalMode::kOpenLoop) {
      RunLoggedEpisode(s, policy.DrivenBySumo() ? nullptr : &policy, opt, &r);
      if (policy.DrivenBySumo()) r.mode = "sumo-drives-ego";
    } else {
      ClosedLoopEpisode(s, policy, opt, &r).Run();
    }
  } catch (const PolicyContractError& e) {
    r.ok = false;
    r.error = e.what();
    r.policy_broken = true;
  } catch (const std::exception& e) {
    r.ok = false;
    r.error = e.what();
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace wrft::harness
