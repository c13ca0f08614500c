// The sumo-gui viewer: a World over libtraci that replays the episode's ego inputs.
#include "harness/sim/sumo_gui_viewer.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "core/polygon2.h"
#include "harness/sim/sumo_client.h"
#include "harness/sim/sumo_map.h"
#include "scoring/geometry2.h"
#include "scoring/path.h"

namespace wrft::harness {

namespace fs = std::filesystem;

SumoGuiViewer::SumoGuiViewer(std::unique_ptr<World> world, SumoGuiOptions gui)
    : world_(std::move(world)), gui_(std::move(gui)) {}

void SumoGuiViewer::CheckCanRun(const SumoGuiOptions& gui) {
  if (FindProgram(gui.binary).empty()) {
    throw std::runtime_error("--sumo-gui: cannot run '" + gui.binary +
                             "' (not found on PATH; it comes with Debian's sumo package)");
  }
  if (IsGuiProgram(gui.binary) && !std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
    throw std::runtime_error(
        "--sumo-gui: no display (DISPLAY is not set); run on a desktop or over ssh -X, or under "
        "xvfb-run with --sumo-gui-screenshots DIR to keep pictures of the view");
  }
}

namespace {

// The view of an episode: the ego's start and its route ahead, as far as it can drive in the
// episode at the start lane's speed limit (60 to 250 m), in a 1280 x 800 window. sumo-gui's zoom
// is relative to the whole network (100: the network's boundary fits the window).
struct Viewport {
  double x = 0.0, y = 0.0, zoom_percent = 100.0;
};

Box2 Grow(const Box2& b, double x, double y) {
  return {std::min(b.min_x, x), std::min(b.min_y, y), std::max(b.max_x, x), std::max(b.max_y, y)};
}

std::optional<Viewport> RouteAhead(const scenarios::ScenarioSpec& s) {
  const Map* map = CachedSumoMap(s.network_path);
  if (!map || s.ego.route_edges.empty()) return std::nullopt;
  const Lane* start_lane =
      map->FindLane(s.ego.route_edges.front() + "_" + std::to_string(s.ego.start_lane_index));
  if (!start_lane) return std::nullopt;
  const Pose2 start = scoring::Path(start_lane->centerline).PoseAt(s.ego.start_position_m);
  const double horizon_m =
      std::clamp(0.8 * s.duration_s * start_lane->speed_limit_mps, 60.0, 250.0);
  Box2 view{start.x - 20.0, start.y - 20.0, start.x + 20.0, start.y + 20.0};
  Box2 net = view;
  const std::set<std::string> route(s.ego.route_edges.begin(), s.ego.route_edges.end());
  for (const Lane& lane : map->lanes) {
    if (lane.centerline.empty()) continue;
    const Box2 b = BoundsOf(lane.centerline);  // the network's extent: vertices suffice
    net = Grow(Grow(net, b.min_x, b.min_y), b.max_x, b.max_y);
    if (!route.count(lane.road_segment_id)) continue;
    // The route within the horizon: sampled, since a straight edge has only its two ends.
    const scoring::Path path(lane.centerline);
    for (double d = 0.0; d <= path.LengthM(); d += 5.0) {
      const Pose2 p = path.PoseAt(d);
      if (std::hypot(p.x - start.x, p.y - start.y) <= horizon_m) view = Grow(view, p.x, p.y);
    }
  }
  const double aspect = 1280.0 / 800.0;
  auto extent = [&](const Box2& b) {
    return std::max(b.max_x - b.min_x, (b.max_y - b.min_y) * aspect);
  };
  Viewport v;
  v.x = 0.5 * (view.min_x + view.max_x);
  v.y = 0.5 * (view.min_y + view.max_y);
  v.zoom_percent = std::max(100.0, 100.0 * extent(net) / (1.2 * extent(view)));
  return v;
}

// sumo-gui reads its settings file at every load, so the kept window takes each episode's view.
void WriteGuiSettings(const fs::path& file, const std::optional<Viewport>& v) {
  std::ofstream out(file);
  out << "<viewsettings>\n  <scheme name=\"real world\"/>\n";
  if (v) {
    out << "  <viewport zoom=\"" << v->zoom_percent << "\" x=\"" << v->x << "\" y=\"" << v->y
        << "\"/>\n";
  }
  out << "</viewsettings>\n";
  if (!out) throw std::runtime_error("--sumo-gui: cannot write " + file.string());
}

fs::path GuiSettingsFile() {
  return fs::temp_directory_path() / ("wrft-sumo-gui-" + std::to_string(::getpid()) + ".xml");
}

}  // namespace

std::unique_ptr<SumoGuiViewer> SumoGuiViewer::Open(const scenarios::ScenarioSpec& s, uint64_t seed,
                                                   const WorldOptions& world_options,
                                                   const SumoGuiOptions& gui) {
  CheckCanRun(gui);
  if (!gui.screenshot_dir.empty()) fs::create_directories(gui.screenshot_dir);
  WorldOptions options = world_options;
  options.log_sumo_incidents = false;  // the episode's World logs them
  options.sumo_binary = gui.binary;
  options.keep_sumo_process = true;  // one window for the whole suite
  options.sumo_extra_args.clear();
  if (IsGuiProgram(gui.binary)) {
    WriteGuiSettings(GuiSettingsFile(), RouteAhead(s));
    // sumo-gui's own --delay does not pace a simulation that TraCI steps (measured: a 15 s episode
    // with --delay 100 ran in under 3 s), so CatchUp paces the steps itself.
    options.sumo_extra_args = {
        "--start",       "true",     "--quit-on-end",       "true",
        "--window-size", "1280,800", "--gui-settings-file", GuiSettingsFile().string()};
  }
  auto viewer =
      std::unique_ptr<SumoGuiViewer>(new SumoGuiViewer(World::Open(s, seed, options), gui));
  viewer->DrawEgo();
  return viewer;
}

std::unique_ptr<SumoGuiViewer> SumoGuiViewer::OpenUnlessLost(const scenarios::ScenarioSpec& s,
                                                             uint64_t seed,
                                                             const WorldOptions& world_options,
                                                             const SumoGuiOptions& gui) {
  if (any_lost_) return nullptr;
  try {
    return Open(s, seed, world_options, gui);
  } catch (const std::exception& e) {
    any_lost_ = true;
    std::cerr << "wrft: " << s.name << ": could not open sumo-gui (" << e.what()
              << "); the run goes on without it\n";
    return nullptr;
  }
}

SumoGuiViewer::~SumoGuiViewer() {
  world_.reset();
  // sumo-gui read the settings file when this episode loaded; the next viewer writes it anew.
  std::error_code ignored;
  fs::remove(GuiSettingsFile(), ignored);
}

void SumoGuiViewer::CatchUp(const World& episode) {
  if (lost_) return;
  const std::vector<EgoState>& inputs = episode.ego_inputs();
  const size_t done = world_->ego_inputs().size();
  if (done > inputs.size()) {
    throw std::logic_error("SumoGuiViewer::CatchUp: the episode's World went back in time");
  }
  try {
    for (size_t i = done; i < inputs.size(); ++i) {
      const EgoState& e = inputs[i];
      world_->ApplyEgo(e.X_W_rear_axle, e.velocity_body_mps.x, e.acceleration_body_mps2.x);
      // At most one shown step per delay_ms of wall time (the episode's warm-up is not paced).
      const auto now = std::chrono::steady_clock::now();
      if (next_step_ > now) std::this_thread::sleep_until(next_step_);
      next_step_ = std::max(now, next_step_) + std::chrono::milliseconds(gui_.delay_ms);
      world_->Step();
    }
    if (done < inputs.size()) DrawEgo();
  } catch (const std::exception& e) {
    Lose(e);
  }
}

bool SumoGuiViewer::any_lost_ = false;

void SumoGuiViewer::Lose(const std::exception& e) {
  lost_ = true;
  any_lost_ = true;
  world_->set_keep_sumo_process(false);
  std::cerr << "wrft: " << world_->scenario().name << ": lost sumo-gui (" << e.what()
            << "); the run goes on without it\n";
}

void SumoGuiViewer::DrawEgo() {
  SumoClient& sumo = world_->sumo();
  if (!sumo.HasGui()) return;
  const Pose2 X = world_->Ego().X_W_rear_axle;
  if (!world_->EgoIsSumoVehicle()) {
    const auto corners = scoring::EgoCorners(X, scoring::VehicleParams());
    sumo.DrawPolygon("wrft_ego", {corners.begin(), corners.end()}, {230, 30, 30, 255},
                     /*filled=*/true, 0.1);
  }
}

void SumoGuiViewer::ShowPlan(const Pose2& X_W_ego, const Trajectory& plan_ego) {
  SumoClient& sumo = world_->sumo();
  const int window = plans_shown_++;
  if (lost_ || !sumo.HasGui()) return;
  std::vector<Point2> line = {{X_W_ego.x, X_W_ego.y}};
  for (const TrajectoryPoint& p : plan_ego.points()) {
    const Point2 q = EgoToWorld(X_W_ego, Point2{p.x_m, p.y_m});
    if (std::isfinite(q.x) && std::isfinite(q.y)) line.push_back(q);
  }
  try {
    if (line.size() >= 2) {
      sumo.DrawPolygon("wrft_plan", line, {20, 200, 255, 255}, /*filled=*/false, 0.4);
    }
    if (!gui_.screenshot_dir.empty()) {
      // sumo-gui writes the picture after the next simulation step.
      const std::string name = world_->scenario().name + "_" + std::to_string(window) + ".png";
      sumo.Screenshot((fs::path(gui_.screenshot_dir) / name).string(), 1280, 800);
    }
  } catch (const std::exception& e) {
    Lose(e);
  }
}

}  // namespace wrft::harness
