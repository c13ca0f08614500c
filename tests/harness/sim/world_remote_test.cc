// The World over libtraci (a `sumo` process wrft starts and drives over TraCI) against the
// embedded one, and the sumo-gui viewer that relies on it: same scenario, seed and ego inputs
// give the same simulation bit for bit, forks included. Runs headless: the viewer is exercised
// with the `sumo` program (the same client code as sumo-gui, without a window); the windowed path
// is tests/sumo_gui_in_xvfb.sh.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "harness/sim/agent_futures.h"
#include "harness/sim/route_follower.h"
#include "harness/sim/sumo_client.h"
#include "harness/sim/sumo_gui_viewer.h"
#include "harness/sim/world.h"
#include "scenarios/scenario_loader.h"

namespace wrft::harness {
namespace {

using ::testing::HasSubstr;

// Everything a snapshot says, doubles as exact hex floats, one line per item.
std::vector<std::string> Exact(const WorldSnapshot& snap) {
  auto hex = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", v);
    return std::string(buf);
  };
  std::vector<std::string> out = {
      "t " + hex(snap.time_s) + " ego " + hex(snap.ego.X_W_rear_axle.x) + " " +
      hex(snap.ego.X_W_rear_axle.y) + " " + hex(snap.ego.X_W_rear_axle.yaw_rad) + " edge " +
      snap.ego_edge_id + " command " + std::to_string(static_cast<int>(snap.command))};
  for (const AgentBox& a : snap.agents) {
    out.push_back(a.id + " " + std::to_string(static_cast<int>(a.cls)) + " " + hex(a.length_m) +
                  " " + hex(a.X_W_center.x) + " " + hex(a.X_W_center.y) + " " +
                  hex(a.X_W_center.yaw_rad) + " " + hex(a.velocity_world_mps.x) + " " +
                  hex(a.velocity_world_mps.y));
  }
  for (const TrafficLightLink& l : snap.traffic_lights) {
    out.push_back(l.connector_lane_id + " " + l.state);
  }
  return out;
}

WorldOptions Remote(WorldOptions o = {}) {
  o.sumo_binary = "sumo";
  return o;
}

// 8 s along the route with the ego in SUMO (traffic reacts to it), a snapshot after every step.
std::vector<std::vector<std::string>> Drive(const scenarios::ScenarioSpec& s,
                                            const WorldOptions& options) {
  std::unique_ptr<World> world = World::Open(s, s.seed, options);
  RouteFollower follower(*world, std::max(3.0, s.ego.start_speed_mps));
  std::vector<std::vector<std::string>> states = {Exact(world->Snapshot())};
  for (int i = 0; i < 80; ++i) {
    follower.Advance(*world, 0.1);
    world->Step();
    states.push_back(Exact(world->Snapshot()));
  }
  return states;
}

TEST(RemoteWorld, SameSimulationAsEmbeddedBitForBit) {
  // Every smoke scenario: dense traffic, a red light event, a ramp, a cut-in, pedestrians.
  for (const scenarios::ScenarioSpec& s : scenarios::LoadSuite("smoke").scenarios) {
    SCOPED_TRACE(s.name);
    const auto embedded = Drive(s, {});
    const auto remote = Drive(s, Remote());
    ASSERT_EQ(remote.size(), embedded.size());
    size_t agents_seen = 0;
    for (size_t k = 0; k < embedded.size(); ++k) {
      ASSERT_EQ(remote[k], embedded[k]) << "step " << k;
      agents_seen += embedded[k].size() - 1;
    }
    EXPECT_GT(agents_seen, 100u);  // the comparison covered real traffic
  }
}

TEST(RemoteWorld, ForksOverTraciRestoreExactly) {
  const scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios.front();
  std::unique_ptr<World> world = World::Open(s, s.seed, Remote());
  EXPECT_EQ(world->sumo().Name(), "libtraci");
  for (int i = 0; i < 10; ++i) world->Step();
  const auto before = Exact(world->Snapshot());
  const Pose2 X = world->Snapshot().ego.X_W_rear_axle;
  ForkMethod used = ForkMethod::kProcess;
  const std::vector<scoring::AgentTrack> futures = ReactiveFutures(
      *world,
      [&](double t) {
        return X * Pose2{8.0 * t, 0.0, 0.0};
      },
      [](double) { return 8.0; }, 20, ForkMethod::kProcess, &used);
  EXPECT_EQ(used, ForkMethod::kReplay);  // the simulation is another process: replayed
  EXPECT_FALSE(futures.empty());
  EXPECT_EQ(Exact(world->Snapshot()), before);
}

TEST(RemoteWorld, OneOfEachKindAtATime) {
  const scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios.front();
  std::unique_ptr<World> remote = World::Open(s, s.seed, Remote());
  std::unique_ptr<World> embedded = World::Open(s, s.seed);  // a different SUMO: allowed
  try {
    World::Open(s, s.seed, Remote());
    FAIL() << "a second World over libtraci opened";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("already open"));
  }
  // Both step in lock step.
  for (int i = 0; i < 20; ++i) {
    remote->Step();
    embedded->Step();
  }
  EXPECT_EQ(Exact(remote->Snapshot()), Exact(embedded->Snapshot()));
}

// A kept SUMO process is reloaded by the next World instead of starting another, and the reloaded
// simulation is the same as a fresh one, bit for bit.
TEST(RemoteWorld, KeptProcessIsReusedAndReloadsExactly) {
  const std::vector<scenarios::ScenarioSpec> smoke = scenarios::LoadSuite("smoke").scenarios;
  WorldOptions keep = Remote();
  keep.keep_sumo_process = true;
  const int starts = RemoteSumoStarts();
  {
    std::unique_ptr<World> first = World::Open(smoke[0], smoke[0].seed, keep);
    for (int i = 0; i < 10; ++i) first->Step();
  }
  EXPECT_EQ(RemoteSumoStarts(), starts + 1);
  const auto reused = Drive(smoke[1], keep);
  EXPECT_EQ(RemoteSumoStarts(), starts + 1) << "the kept process was not reused";
  const auto embedded = Drive(smoke[1], {});
  ASSERT_EQ(reused.size(), embedded.size());
  for (size_t k = 0; k < embedded.size(); ++k) ASSERT_EQ(reused[k], embedded[k]) << "step " << k;
  // Other arguments: not the same program, so a new process.
  WorldOptions other = keep;
  other.sumo_extra_args = {"--no-internal-links", "false"};
  { std::unique_ptr<World> w = World::Open(smoke[1], smoke[1].seed, other); }
  EXPECT_EQ(RemoteSumoStarts(), starts + 2);
  CloseParkedRemoteSumoClient();
  { std::unique_ptr<World> w = World::Open(smoke[1], smoke[1].seed, other); }
  EXPECT_EQ(RemoteSumoStarts(), starts + 3);
  CloseParkedRemoteSumoClient();
}

TEST(RemoteWorld, MissingProgramIsOneClearError) {
  const scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios.front();
  WorldOptions o;
  o.sumo_binary = "/nonexistent/sumo";
  try {
    World::Open(s, s.seed, o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("could not start '/nonexistent/sumo'"));
    EXPECT_THAT(e.what(), HasSubstr(s.source));
  }
}

// The viewer replays the episode's real steps only: across reactive forks (save, 5 s what-if,
// restore) it stays equal to the episode's World, step for step.
TEST(SumoGuiViewer, MirrorsTheEpisodeAcrossForks) {
  for (bool ego_in_sumo : {true, false}) {
    SCOPED_TRACE(ego_in_sumo ? "reactive (ego in SUMO)" : "non-reactive (ego drawn)");
    const scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios[3];  // cut-in
    WorldOptions options;
    options.ego_in_sumo = ego_in_sumo;
    std::unique_ptr<World> world = World::Open(s, s.seed, options);
    SumoGuiOptions gui;
    gui.binary = "sumo";
    gui.delay_ms = 0;
    std::unique_ptr<SumoGuiViewer> viewer = SumoGuiViewer::Open(s, s.seed, options, gui);
    RouteFollower follower(*world, std::max(3.0, s.ego.start_speed_mps));
    for (int k = 0; k < 60; ++k) {
      if (k % 5 == 0) {
        const Pose2 X = world->Snapshot().ego.X_W_rear_axle;
        ReactiveFutures(
            *world,
            [&](double t) {
              return X * Pose2{12.0 * t, 0.0, 0.0};
            },
            [](double) { return 12.0; }, 50);
        viewer->ShowPlan(X, Trajectory({{0.5, 5.0, 0.0, 0.0}, {1.0, 10.0, 0.0, 0.0}}));
      }
      follower.Advance(*world, 0.1);
      world->Step();
      viewer->CatchUp(*world);
      ASSERT_EQ(Exact(viewer->world().Snapshot()), Exact(world->Snapshot())) << "step " << k;
    }
    EXPECT_FALSE(viewer->lost());
  }
}

TEST(SumoGuiViewer, NoDisplayOrNoProgramIsOneClearError) {
  SumoGuiOptions gui;
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  ::unsetenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const std::string saved_wayland = wayland ? wayland : "";
  ::unsetenv("WAYLAND_DISPLAY");
  try {
    SumoGuiViewer::CheckCanRun(gui);
    FAIL() << "no error without a display";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no display (DISPLAY is not set)"));
    EXPECT_THAT(e.what(), HasSubstr("xvfb-run"));
  }
  if (display) ::setenv("DISPLAY", saved.c_str(), 1);
  if (wayland) ::setenv("WAYLAND_DISPLAY", saved_wayland.c_str(), 1);
  gui.binary = "no-such-sumo-gui";
  try {
    SumoGuiViewer::CheckCanRun(gui);
    FAIL() << "no error for a missing program";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot run 'no-such-sumo-gui'"));
  }
}

// A real sumo-gui window (run by CTest under xvfb-run as sumo_gui_window_in_xvfb; skipped where
// there is no display): the ego is drawn as a red box and its plan as a cyan line.
TEST(SumoGuiWindow, ShowsTheEgoAndItsPlan) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no display (CTest runs this under xvfb-run)";
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wrft-gui-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios.front();
  WorldOptions options;
  options.ego_in_sumo = false;  // non-reactive: the ego is a drawn box
  std::unique_ptr<World> world = World::Open(s, s.seed, options);
  SumoGuiOptions gui;
  gui.delay_ms = 0;
  gui.screenshot_dir = dir.string();
  {
    std::unique_ptr<SumoGuiViewer> viewer = SumoGuiViewer::Open(s, s.seed, options, gui);
    RouteFollower follower(*world, 10.0);
    for (int k = 0; k < 20; ++k) {
      follower.Advance(*world, 0.1);
      world->Step();
      viewer->CatchUp(*world);
    }
    const Pose2 X = world->Snapshot().ego.X_W_rear_axle;
    viewer->ShowPlan(X, Trajectory({{1.0, 8.0, 0.0, 0.0}, {2.0, 16.0, 0.0, 0.0}}));
    follower.Advance(*world, 0.1);
    world->Step();
    viewer->CatchUp(*world);  // sumo-gui writes the screenshot at this step
    EXPECT_FALSE(viewer->lost());
  }
  const cv::Mat shot = cv::imread((dir / (s.name + "_0.png")).string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(shot.empty()) << "no screenshot in " << dir;
  EXPECT_EQ(shot.cols, 1280);
  EXPECT_EQ(shot.rows, 800);
  auto count = [&](const cv::Vec3b& bgr, const cv::Rect& where) {
    int n = 0;
    for (int y = where.y; y < where.y + where.height; ++y) {
      for (int x = where.x; x < where.x + where.width; ++x) {
        const cv::Vec3b p = shot.at<cv::Vec3b>(y, x);
        n += std::abs(p[0] - bgr[0]) + std::abs(p[1] - bgr[1]) + std::abs(p[2] - bgr[2]) < 30;
      }
    }
    return n;
  };
  const cv::Rect all(0, 0, shot.cols, shot.rows);
  const cv::Vec3b ego_red(30, 30, 230), plan_cyan(255, 200, 20);
  // The ego box (5.2 x 2.3 m at about 3.4 px/m in this view) and a 16 m plan line ahead of it.
  const int red = count(ego_red, all), cyan = count(plan_cyan, all);
  EXPECT_GT(red, 60);
  EXPECT_LT(red, 2000);
  EXPECT_GT(cyan, 30);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wrft::harness
