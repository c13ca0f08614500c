// The episode loop, per-window scoring and the episode metrics.
#include "harness/eval/episode.h"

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
#include "harness/sim/world.h"
#include "scoring/centerline.h"
#include "scoring/geometry2.h"
#include "scoring/map_index.h"
#include "scoring/pdm_closed.h"
#include "scoring/scene_json.h"
#include "scoring/trajectory_sim.h"

namespace wrft::harness {

namespace {

// One renderer per process, its static scene rebuilt when the network changes.
render::Renderer& ProcessRenderer(const Map& map, const std::string& network, uint64_t seed) {
  static std::unique_ptr<render::Renderer> renderer;
  static std::string loaded;
  if (!renderer) renderer = render::MakeRenderer();
  const std::string key = network + "#" + std::to_string(seed);
  if (loaded != key) {
    render::StaticSceneParams params;
    params.seed = seed;
    renderer->SetStaticScene(render::BuildStaticMesh(map, params));
    loaded = key;
  }
  return *renderer;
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

// One executed 0.1 s step of the ego: off-road time, box overlaps, time to collision.
void AddExecutedStep(const EgoState& ego, const std::vector<AgentBox>& agents,
                     const scoring::MapIndex& index, const scoring::VehicleParams& vehicle,
                     double* ttc_min, EpisodeResult* r) {
  const auto corners = scoring::EgoCorners(ego.X_W_rear_axle, vehicle);
  bool off = false;
  for (const Point2& c : corners) off = off || !index.drivable.AnyContains(c);
  if (off) r->off_road_s += 0.1;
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
  double sum = 0.0;
  for (const WindowResult& w : r->windows) sum += w.score.pdms;
  r->mean_pdms = r->windows.empty() ? 0.0 : sum / r->windows.size();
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
  const int steps = static_cast<int>(std::lround(s.duration_s / 0.1));
  TrafficRecording rec;
  std::vector<EgoState> ego;
  std::vector<std::vector<TrafficLightLink>> lights;
  std::vector<DrivingCommand> commands;
  for (int k = 0; k <= steps + 50; ++k) {
    if (k > 0) world->Step();
    if (viewer) viewer->CatchUp(*world);
    WorldSnapshot snap = world->Snapshot();
    ego.push_back(snap.ego);
    commands.push_back(snap.command);
    rec.steps.push_back(std::move(snap.agents));
    lights.push_back(std::move(snap.traffic_lights));
  }
  const Pose2 start = ego.front().X_W_rear_axle;
  const scoring::Path route_path =
      scoring::FindCenterline(world->map(), world->route(), start, index, vehicle, 1000).path;
  scoring::ScoringScene scene;
  scene.token = s.name;
  scene.map = world->map();
  scene.map.IndexLanes();
  scene.route = world->route();
  double ttc_min = 3.0;
  for (int k = 0; k < steps; k += 5) {
    scene.ego = ego[k];
    scene.agents = FuturesFromRecording(rec, k, 50);
    scene.red_light_lane_ids.clear();
    for (const TrafficLightLink& l : lights[k]) {
      if (l.state == 'r' || l.state == 'R') scene.red_light_lane_ids.push_back(l.connector_lane_id);
    }
    std::vector<TrajectoryPoint> pts;
    for (int i = 1; i <= 8; ++i) {
      const Pose2 X_E = WorldToEgo(ego[k].X_W_rear_axle,
                                   ego[std::min<size_t>(k + 5 * i, ego.size() - 1)].X_W_rear_axle);
      pts.push_back({0.5 * i, X_E.x, X_E.y, X_E.yaw_rad});
    }
    PolicyPlan policy_plan{Trajectory(pts), std::nullopt, std::nullopt, {}};
    if (policy) {
      Observation obs;
      obs.time_s = 0.1 * k;
      obs.ego = ego[k];
      obs.command = commands[k];
      render::Frames frames;
      if (policy->NeedsImages()) {
        std::vector<render::TrafficLightState> ls;
        for (const TrafficLightLink& l : lights[k]) ls.push_back({l.connector_lane_id, l.state});
        render::Renderer& renderer = ProcessRenderer(world->map(), s.network_path, s.seed);
        frames = renderer.Render(render::BuildDynamicMesh(rec.steps[k], ls, world->map()),
                                 ego[k].X_W_rear_axle, *policy->Rig(), render::RenderOptions{});
        obs.frames = &frames;
      }
      if (policy->Privileged()) obs.scene = &scene;
      policy_plan = policy->Plan(obs);
    }
    const scoring::PdmScorer scorer(scene);
    const scoring::PdmClosedPlan reference = scoring::PlanPdmClosed(scorer);
    WindowResult w;
    w.window = static_cast<int>(r->windows.size());
    w.time_s = 0.1 * k;
    w.plan_ego = policy_plan.traj_ego;
    w.score = scorer.ScorePlans(reference.reference, {w.plan_ego}).at(0);
    w.score.states.clear();
    w.X_W_ego = ego[k].X_W_rear_axle;
    if (AddWindow(std::move(w), r)) {
      r->worst_agents = rec.steps[k];
      r->worst_plan = policy_plan;
    }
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

EpisodeResult RunEpisode(const scenarios::ScenarioSpec& s, Policy& policy,
                         const EpisodeOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  EpisodeResult r;
  r.scenario = s.name;
  r.family = s.family;
  r.tags = s.tags;
  r.mode = scenarios::EvalModeName(s.mode);
  r.policy = policy.Name();
  try {
    if (policy.DrivenBySumo() || s.mode == scenarios::EvalMode::kOpenLoop) {
      RunLoggedEpisode(s, policy.DrivenBySumo() ? nullptr : &policy, opt, &r);
      if (policy.DrivenBySumo()) r.mode = "sumo-drives-ego";
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      return r;
    }
    const bool reactive = s.mode == scenarios::EvalMode::kClosedLoopReactive;
    // Non-reactive: the ego is not in SUMO, so traffic runs exactly as in the recording, which
    // is also the exact future for scoring every window.
    TrafficRecording recording;
    if (!reactive) recording = RecordTraffic(s, s.seed, 5.0);
    WorldOptions wopt;
    wopt.ego_in_sumo = reactive;
    std::unique_ptr<World> world = World::Open(s, s.seed, wopt);
    std::unique_ptr<SumoGuiViewer> viewer =
        opt.sumo_gui ? SumoGuiViewer::OpenUnlessLost(s, s.seed, wopt, *opt.sumo_gui) : nullptr;
    const scoring::VehicleParams vehicle;
    const scoring::MapIndex index = scoring::BuildMapIndex(world->map(), world->route());
    const Pose2 start = world->Snapshot().ego.X_W_rear_axle;
    const scoring::Path route_path =
        scoring::FindCenterline(world->map(), world->route(), start, index, vehicle, 1000).path;
    const double s_start = route_path.Project({start.x, start.y});

    scoring::ScoringScene scene;
    scene.token = s.name;
    scene.map = world->map();
    scene.map.IndexLanes();
    scene.route = world->route();

    const int steps = static_cast<int>(std::lround(s.duration_s / 0.1));
    const int plan_every = std::max(1, static_cast<int>(std::lround(opt.planning_period_s / 0.1)));
    std::vector<scoring::SimState> executed;
    cv::VideoWriter video;
    scoring::SimState carried = scoring::InitialSimState(world->Snapshot().ego);
    double ttc_min = 3.0;
    r.executed_world.push_back(start);
    for (int k = 0; k < steps; ++k) {
      if (k % plan_every == 0) {
        const WorldSnapshot snap = world->Snapshot();
        scene.ego = snap.ego;
        scene.red_light_lane_ids.clear();
        for (const TrafficLightLink& l : snap.traffic_lights) {
          if (l.state == 'r' || l.state == 'R')
            scene.red_light_lane_ids.push_back(l.connector_lane_id);
        }
        // Futures for scoring: recorded (non-reactive) or a constant-velocity fork placeholder
        // until the plan is known (reactive, below).
        if (!reactive) scene.agents = FuturesFromRecording(recording, k, 50);
        Observation obs;
        obs.time_s = snap.time_s;
        obs.ego = snap.ego;
        obs.command = snap.command;
        render::Frames frames, observer_frames;
        const render::RigSpec* observer_rig = opt.observer ? opt.observer->Rig() : nullptr;
        if (policy.NeedsImages() || observer_rig) {
          std::vector<render::TrafficLightState> lights;
          for (const TrafficLightLink& l : snap.traffic_lights)
            lights.push_back({l.connector_lane_id, l.state});
          ScopedTimer timer(&r.render_s);
          render::Renderer& renderer = ProcessRenderer(world->map(), s.network_path, s.seed);
          const render::Mesh dynamic = render::BuildDynamicMesh(snap.agents, lights, world->map());
          if (policy.NeedsImages()) {
            frames = renderer.Render(dynamic, snap.ego.X_W_rear_axle, *policy.Rig(),
                                     render::RenderOptions{});
            obs.frames = &frames;
          }
          // The observer's rig, unless the policy's frames are already those.
          if (observer_rig && (!policy.NeedsImages() || policy.Rig()->source != observer_rig->source ||
                               policy.Rig()->rig.cameras.front().width_px !=
                                   observer_rig->rig.cameras.front().width_px)) {
            observer_frames = renderer.Render(dynamic, snap.ego.X_W_rear_axle, *observer_rig,
                                              render::RenderOptions{});
          }
        }
        if (reactive) {
          // Privileged policies see the current agents (constant-velocity futures are PDM-Closed's
          // own forecast anyway).
          scene.agents.clear();
          for (const AgentBox& a : snap.agents) {
            scoring::AgentTrack t{a.id, a.cls, a.length_m, a.width_m, {}};
            t.steps.push_back(scoring::AgentSample{a.X_W_center, a.velocity_world_mps});
            scene.agents.push_back(t);
          }
        }
        if (policy.Privileged()) obs.scene = &scene;
        PolicyPlan plan;
        {
          ScopedTimer timer(&r.policy_s);
          plan = policy.Plan(obs);
        }
        // The executed motion: the plan through the LQR tracker and bicycle model (an invalid plan
        // is recorded as such and the ego brakes).
        const std::string why = plan.traj_ego.Validate(2);
        // Execution continues the vehicle's own state (steering angle and rates carry over between
        // windows); only the scoring simulation restarts from NAVSIM's zero-steering state.
        const std::vector<Pose2> executed_reference = scoring::BuildReferencePoses(
            snap.ego, why.empty() ? plan.traj_ego : BrakingPlan(snap.ego.velocity_body_mps.x), 41,
            0.1);
        executed = scoring::TrackReference(carried, executed_reference, 0.1, vehicle,
                                           scoring::LqrParams());
        if (reactive) {
          scene.agents = ReactiveFutures(
              *world,
              [&](double t) {
                const auto& st =
                    executed[std::min<size_t>(executed.size() - 1, std::lround(t / 0.1))];
                return Pose2{st.x_m, st.y_m, st.heading_rad};
              },
              [&](double t) {
                return executed[std::min<size_t>(executed.size() - 1, std::lround(t / 0.1))].vx_mps;
              },
              50);
        }
        const auto scoring_t0 = std::chrono::steady_clock::now();
        const scoring::PdmScorer scorer(scene);
        const scoring::PdmClosedPlan reference = scoring::PlanPdmClosed(scorer);
        if (const char* dump = std::getenv("WRFT_DUMP_SCENES")) {
          // Created, or one clear error (never a silent run that writes nothing).
          std::error_code ec;
          std::filesystem::create_directories(dump, ec);
          if (!std::filesystem::is_directory(dump)) {
            throw std::runtime_error(std::string("WRFT_DUMP_SCENES='") + dump +
                                     "': cannot create that folder");
          }
          // Debugging aid: every window's scene and plan, ready for `wrft score`.
          const std::string stem =
              std::string(dump) + "/" + s.name + "_" + std::to_string(r.windows.size());
          std::ofstream(stem + ".scene.json") << scoring::SceneToJson(scene);
          nlohmann::json pj;
          for (const TrajectoryPoint& p : plan.traj_ego.points())
            pj["points"].push_back({p.t_s, p.x_m, p.y_m, p.yaw_rad});
          std::ofstream(stem + ".plan.json") << pj.dump();
        }
        if (viewer) viewer->ShowPlan(snap.ego.X_W_rear_axle, plan.traj_ego);
        WindowResult w;
        w.window = static_cast<int>(r.windows.size());
        w.time_s = snap.time_s;
        w.score = scorer.ScorePlans(reference.reference, {plan.traj_ego}).at(0);
        r.scoring_s +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - scoring_t0).count();
        w.score.states.clear();
        w.plan_ego = plan.traj_ego;
        w.X_W_ego = snap.ego.X_W_rear_axle;
        w.command = snap.command;
        if (!opt.video_path.empty()) {
          BevInputs bev;
          bev.X_W_ego = w.X_W_ego;
          bev.agents = snap.agents;
          bev.plan_ego = &w.plan_ego;
          bev.policy_plan = &plan;
          bev.executed_world = &r.executed_world;
          std::ostringstream label;
          label << s.name << "  t " << std::fixed << std::setprecision(1) << snap.time_s
                << " s  PDMS " << std::setprecision(3) << w.score.pdms;
          bev.label = label.str();
          cv::Mat frame = BevImage(world->map(), bev);
          if (obs.frames) {
            cv::Mat cams =
                RgbImage(frames.stitched.width > 0 ? frames.stitched : frames.cameras.front());
            cv::resize(cams, cams,
                       cv::Size(frame.cols, std::max(1, cams.rows * frame.cols / cams.cols)));
            cv::vconcat(frame, cams, frame);
          }
          if (!video.isOpened()) {
            video.open(opt.video_path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                       1.0 / opt.planning_period_s, frame.size());
            if (!video.isOpened()) throw std::runtime_error("cannot write video " + opt.video_path);
          }
          video.write(frame);
        }
        if (opt.observer) {
          TickView tick;
          tick.window = w.window;
          tick.time_s = snap.time_s;
          tick.step = k;
          tick.observation = &obs;
          tick.frames = observer_frames.cameras.empty() ? obs.frames : &observer_frames;
          tick.scene = &scene;
          tick.plan = &plan;
          tick.score = &w.score;
          tick.route_path = &route_path;
          opt.observer->OnTick(tick);
        }
        if (AddWindow(std::move(w), &r)) {
          r.worst_agents = snap.agents;
          r.worst_plan = plan;
          r.worst_mosaic_png.clear();
          if (opt.keep_mosaic && obs.frames) {
            std::vector<const render::CameraFrame*> views;
            for (const auto& f : frames.cameras) views.push_back(&f);
            cv::imencode(".png", Mosaic(views), r.worst_mosaic_png);
          }
        }
      }
      const scoring::SimState& next = executed[(k % plan_every) + 1];
      carried = next;
      world->ApplyEgo(Pose2{next.x_m, next.y_m, next.heading_rad}, next.vx_mps, next.ax_mps2);
      WorldSnapshot after;
      {
        ScopedTimer timer(&r.sumo_s);
        world->Step();
        after = world->Snapshot();
      }
      if (viewer) viewer->CatchUp(*world);
      r.executed_world.push_back(after.ego.X_W_rear_axle);
      AddExecutedStep(after.ego, after.agents, index, vehicle, &ttc_min, &r);
    }
    FinishEpisode(route_path, s_start, r.executed_world.back(), ttc_min, steps, *world, &r);
    if (opt.observer) opt.observer->OnEpisodeEnd(r);
  } catch (const std::exception& e) {
    r.ok = false;
    r.error = e.what();
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace wrft::harness
