// The SUMO world on the shipped networks and scenarios: loading, map extraction, the ego in the
// loop, forks, determinism, driving commands and bad input. Needs libsumo (one World at a time).
#include "harness/sim/world.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "harness/sim/agent_futures.h"
#include "harness/sim/route_follower.h"
#include "harness/sim/sumo_map.h"
#include "scenarios/scenario_loader.h"
#include "scoring/centerline.h"
#include "scoring/geometry2.h"
#include "scoring/map_index.h"

namespace wrft::harness {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string Net(const std::string& name) {
  return scenarios::ScenariosDir() + "/nets/" + name + "/" + name + ".net.xml";
}

scenarios::ScenarioSpec Simple(const std::string& net, std::vector<std::string> route,
                               double position_m = 20.0, double speed_mps = 10.0) {
  scenarios::ScenarioSpec s;
  s.name = "test";
  s.source = "test.yaml";
  s.network_path = Net(net);
  s.ego.route_edges = std::move(route);
  s.ego.start_position_m = position_m;
  s.ego.start_speed_mps = speed_mps;
  return s;
}

bool OnRoute(const World& world, const Pose2& X) {
  const scoring::MapIndex index = scoring::BuildMapIndex(world.map(), world.route());
  return index.route_lanes.AnyContains({X.x, X.y});
}

TEST(World, EveryShippedScenarioRunsTenSecondsFollowingItsRoute) {
  int checked = 0;
  for (const char* suite : {"navmini", "hard", "smoke"}) {
    for (const scenarios::ScenarioSpec& s : scenarios::LoadSuite(suite).scenarios) {
      SCOPED_TRACE(std::string(suite) + "/" + s.name);
      std::unique_ptr<World> world = World::Open(s, s.seed);
      RouteFollower follower(*world, std::max(5.0, s.ego.start_speed_mps));
      for (int i = 0; i < 100; ++i) {
        follower.Advance(*world, 0.1);
        world->Step();
      }
      const WorldSnapshot snap = world->Snapshot();
      EXPECT_NEAR(snap.time_s, 10.0, 1e-6);
      EXPECT_TRUE(OnRoute(*world, snap.ego.X_W_rear_axle));
      ++checked;
      if (std::string(suite) != "navmini") break;  // hard and smoke use navmini's families
    }
  }
  EXPECT_EQ(checked, 102);
}

TEST(World, MapMatchesSumoForEveryShippedNetwork) {
  for (const char* net :
       {"merge", "intersection4", "tjunction", "roundabout", "grid_town", "rural_curvy"}) {
    SCOPED_TRACE(net);
    const scenarios::ScenarioSpec s = Simple(net, {});
    // Open any route on the net: the first edge is enough to load it.
    scenarios::ScenarioSpec probe = s;
    probe.ego.route_edges = {std::string(net) == "merge"         ? "main_in"
                             : std::string(net) == "grid_town"   ? "A1B1"
                             : std::string(net) == "rural_curvy" ? "east"
                                                                 : "w_in"};
    if (std::string(net) == "roundabout") probe.ego.route_edges = {"e_in"};
    if (std::string(net) == "grid_town") probe.ego.start_lane_index = 1;  // lane 0: sidewalk
    std::unique_ptr<World> world = World::Open(probe, 1);
    const Map& map = world->map();
    int car_lanes = 0;
    for (const std::string& lane_id : libsumo::Lane::getIDList()) {
      const std::vector<std::string> allowed = libsumo::Lane::getAllowed(lane_id);
      // Road surface: every lane some vehicle may use; pedestrian-only lanes are sidewalks.
      if (allowed.empty() || std::any_of(allowed.begin(), allowed.end(),
                                         [](const std::string& c) { return c != "pedestrian"; })) {
        ++car_lanes;
      }
    }
    EXPECT_EQ(static_cast<int>(map.lanes.size()), car_lanes);
    for (const Lane& lane : map.lanes) {
      SCOPED_TRACE(lane.id);
      EXPECT_DOUBLE_EQ(lane.speed_limit_mps, libsumo::Lane::getMaxSpeed(lane.id));
      EXPECT_DOUBLE_EQ(lane.width_m, libsumo::Lane::getWidth(lane.id));
      if (!lane.is_connector) {
        // Edge lanes: the shape's length is the lane length (SUMO writes it to 2 decimals).
        EXPECT_NEAR(PolylineLength(lane.centerline), libsumo::Lane::getLength(lane.id), 0.02);
        // A point on the lane is inside its polygon; 1 m beyond its side edge is not.
        const scoring::Path path(lane.centerline);
        const Pose2 mid = path.PoseAt(0.5 * path.LengthM());
        EXPECT_TRUE(scoring::PointStrictlyInside(lane.polygon.ring, {mid.x, mid.y}));
        const double off = 0.5 * lane.width_m + 1.0;
        const Point2 outside{mid.x - std::sin(mid.yaw_rad) * off,
                             mid.y + std::cos(mid.yaw_rad) * off};
        EXPECT_FALSE(scoring::PointStrictlyInside(lane.polygon.ring, outside));
      }
    }
    for (const RoadSegment& seg : map.road_segments) {
      EXPECT_EQ(
          static_cast<int>(seg.lane_ids.size()),
          static_cast<int>(std::count_if(map.lanes.begin(), map.lanes.end(), [&](const Lane& l) {
            return !l.is_connector && l.road_segment_id == seg.id;
          })));
    }
    if (std::string(net) == "grid_town") {
      EXPECT_GT(map.walkways.size(), 40u);
    }
    if (std::string(net) != "rural_curvy") {
      EXPECT_GT(map.intersections.size(), 0u);
    }
  }
}

TEST(World, EgoMovesWhereItIsPut) {
  std::unique_ptr<World> world = World::Open(Simple("rural_curvy", {"east"}, 50.0, 10.0), 3);
  RouteFollower follower(*world, 10.0);
  for (int i = 0; i < 30; ++i) {
    follower.Advance(*world, 0.1);
    // SUMO's vehicle position is the front bumper: 4.049 m ahead of wrft's rear axle.
    const Point2 wanted = world->Snapshot().ego.X_W_rear_axle * Point2{4.049, 0.0};
    world->Step();
    const std::optional<Pose2> sumo = world->SumoEgoFront();
    ASSERT_TRUE(sumo.has_value());
    EXPECT_LT(std::hypot(sumo->x - wanted.x, sumo->y - wanted.y), 0.01) << "step " << i;
  }
  // Off the road too (for DAC to catch): 6 m to the left of the lane.
  const Pose2 X = world->Snapshot().ego.X_W_rear_axle;
  const Pose2 off = X * Pose2{0.0, 6.0, 0.0};
  world->ApplyEgo(off, 0.0);
  world->Step();
  const Point2 front = off * Point2{4.049, 0.0};
  ASSERT_TRUE(world->SumoEgoFront().has_value());
  EXPECT_LT(std::hypot(world->SumoEgoFront()->x - front.x, world->SumoEgoFront()->y - front.y),
            0.01);
}

// SUMO's own ego (the sumo-expert "human") as a car through a tight right turn (a 5.75 m corner
// whose connector SUMO's netconvert limits to 6.6 m/s): its rear axle moves only along its
// heading (SUMO's own pose, the chord from back to front bumper, slides sideways in a turn), and
// it slows for the corner to a human's lateral acceleration (CurveSpeedParams).
TEST(World, SumoDrivenEgoTurnsLikeACarAndSlowsForTheCorner) {
  scenarios::ScenarioSpec s = Simple("grid_town", {"B1C1", "C1C0"}, 40.0, 8.0);
  s.ego.start_lane_index = 1;  // lane 0: sidewalk
  WorldOptions options;
  options.ego_driven_by_sumo = true;
  std::unique_ptr<World> world = World::Open(s, 7, options);
  const double front_length_m = 4.049;
  std::vector<EgoState> log;
  std::vector<Pose2> chord_rear;  // the rear axle a fixed distance behind SUMO's front bumper
  for (int i = 0; i < 150; ++i) {
    world->Step();
    log.push_back(world->Ego());
    const std::optional<Pose2> front = world->SumoEgoFront();
    ASSERT_TRUE(front.has_value());
    chord_rear.push_back(*front * Pose2{-front_length_m, 0.0, 0.0});
  }
  auto slip = [](const Pose2& a, const Pose2& b) {  // sideways part of a step, m
    const double yaw = a.yaw_rad + 0.5 * WrapAngle(b.yaw_rad - a.yaw_rad);
    return std::abs(-std::sin(yaw) * (b.x - a.x) + std::cos(yaw) * (b.y - a.y));
  };
  double worst_slip = 0.0, worst_chord_slip = 0.0, worst_lateral_accel = 0.0;
  for (size_t k = 1; k < log.size(); ++k) {
    worst_slip = std::max(worst_slip, slip(log[k - 1].X_W_rear_axle, log[k].X_W_rear_axle));
    worst_chord_slip = std::max(worst_chord_slip, slip(chord_rear[k - 1], chord_rear[k]));
  }
  for (size_t k = 5; k + 5 < log.size(); ++k) {
    const double yaw_rate =  // over +-0.5 s, rad/s
        WrapAngle(log[k + 5].X_W_rear_axle.yaw_rad - log[k - 5].X_W_rear_axle.yaw_rad) / 1.0;
    worst_lateral_accel =
        std::max(worst_lateral_accel, std::abs(yaw_rate) * log[k].velocity_body_mps.x);
  }
  // It turned the corner (heading south) ...
  EXPECT_NEAR(WrapAngle(log.back().X_W_rear_axle.yaw_rad + 0.5 * M_PI), 0.0, 0.05);
  // ... with its rear axle rolling, not sliding ...
  EXPECT_LT(worst_slip, 0.02);  // the towed axle of 0.1 s steps: about 1 cm at a shape point
  EXPECT_GT(worst_chord_slip, 0.05) << "SUMO's own pose no longer slides: this test proves nothing";
  // ... at a human's lateral acceleration (3 m/s^2; SUMO's driver alone reaches 4.9 here).
  EXPECT_LT(worst_lateral_accel, 3.3);
  std::cout << "rear axle slip " << worst_slip << " m/step (SUMO's chord " << worst_chord_slip
            << "), lateral acceleration " << worst_lateral_accel << " m/s^2\n";
}

TEST(World, TrafficBehindBrakesWhenTheEgoStops) {
  scenarios::ScenarioSpec s = Simple("rural_curvy", {"east"}, 250.0, 0.0);
  s.flows.push_back({"east", "east", 900.0, 0.0, 3600.0, "car", "best", "max"});
  std::unique_ptr<World> world = World::Open(s, 5);
  const Pose2 stop = world->Snapshot().ego.X_W_rear_axle;
  const double ego_pos = libsumo::Vehicle::getLanePosition("ego");
  for (int i = 0; i < 400; ++i) {
    world->ApplyEgo(stop, 0.0);
    world->Step();
  }
  int queued = 0;
  for (const std::string& v : libsumo::Vehicle::getIDList()) {
    if (v == "ego" || libsumo::Vehicle::getLaneID(v) != "east_0") continue;
    EXPECT_LT(libsumo::Vehicle::getLanePosition(v), ego_pos) << v << " passed through the ego";
    if (libsumo::Vehicle::getSpeed(v) < 0.1) ++queued;
  }
  EXPECT_GE(queued, 2);
  EXPECT_EQ(world->counters().sumo_collisions, 0);
}

std::vector<std::vector<double>> AgentStates(World& world, int steps) {
  std::vector<std::vector<double>> out;
  for (int i = 0; i < steps; ++i) {
    world.Step();
    std::vector<double> row;
    for (const AgentBox& a : world.Snapshot().agents) {
      row.insert(row.end(), {a.X_W_center.x, a.X_W_center.y, a.X_W_center.yaw_rad,
                             a.velocity_world_mps.x, a.velocity_world_mps.y});
    }
    out.push_back(row);
  }
  return out;
}

std::vector<double> Flatten(const WorldSnapshot& snap) {
  std::vector<double> row{snap.time_s, snap.ego.X_W_rear_axle.x, snap.ego.X_W_rear_axle.y};
  for (const AgentBox& a : snap.agents) {
    row.insert(row.end(), {a.X_W_center.x, a.X_W_center.y, a.X_W_center.yaw_rad,
                           a.velocity_world_mps.x, a.velocity_world_mps.y});
  }
  return row;
}

// save(), 50 steps, restore(), 50 steps: identical agent states both times, bit for bit.
TEST(World, SaveRestoreReplaysIdentically) {
  for (const scenarios::ScenarioSpec& s : scenarios::LoadSuite("smoke").scenarios) {
    SCOPED_TRACE(s.name);
    std::unique_ptr<World> world = World::Open(s, s.seed);
    RouteFollower follower(*world, std::max(3.0, s.ego.start_speed_mps));
    for (int i = 0; i < 20; ++i) {
      follower.Advance(*world, 0.1);
      world->Step();
    }
    const std::vector<double> at_save = Flatten(world->Snapshot());
    const auto saved = world->Save();
    const auto after_save = AgentStates(*world, 50);
    EXPECT_NE(Flatten(world->Snapshot()), at_save);
    world->Restore(saved);
    EXPECT_EQ(Flatten(world->Snapshot()), at_save);
    const auto after_restore = AgentStates(*world, 50);
    ASSERT_FALSE(after_save.back().empty());
    EXPECT_EQ(after_restore, after_save);
  }
}

TEST(World, SameSeedSameTrafficOtherSeedDifferent) {
  const scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios.front();
  auto run = [&](uint64_t seed) {
    std::unique_ptr<World> world = World::Open(s, seed);
    return AgentStates(*world, 50);
  };
  const auto a = run(11), b = run(11), c = run(12);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(World, DrivingCommandFromTheRoute) {
  const std::pair<const char*, DrivingCommand> cases[] = {{"n_out", DrivingCommand::kLeft},
                                                          {"s_out", DrivingCommand::kRight},
                                                          {"e_out", DrivingCommand::kStraight}};
  for (const auto& [exit, expected] : cases) {
    std::unique_ptr<World> world = World::Open(Simple("intersection4", {"w_in", exit}), 1);
    EXPECT_EQ(world->Snapshot().command, expected) << exit;
  }
  // The same when wrft's ego is not in SUMO (non-reactive runs and collection): the command
  // comes from the route edge under its front bumper.
  WorldOptions outside;
  outside.ego_in_sumo = false;
  for (const auto& [exit, expected] : cases) {
    std::unique_ptr<World> world = World::Open(Simple("intersection4", {"w_in", exit}), 1, outside);
    EXPECT_EQ(world->Snapshot().command, expected) << exit << ", ego outside SUMO";
  }
}

TEST(World, OnlyOneWorldPerProcess) {
  std::unique_ptr<World> world = World::Open(Simple("tjunction", {"w_in", "e_out"}), 1);
  try {
    World::Open(Simple("tjunction", {"w_in", "e_out"}), 1);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("already open"));
  }
}

std::string OpenError(const scenarios::ScenarioSpec& s) {
  try {
    World::Open(s, 1);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// A worker killed with -9 leaves its work folder; the next process's first World removes it (and
// leaves those of live processes alone).
TEST(World, WorkFoldersOfDeadProcessesAreRemoved) {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);  // a pid that no longer exists
  const fs::path stale = fs::temp_directory_path() / ("wrft-world-" + std::to_string(child) + "-0");
  const fs::path live = fs::temp_directory_path() / ("wrft-world-" + std::to_string(getppid()) + "-99");
  fs::create_directories(stale);
  fs::create_directories(live);
  // This process may have opened Worlds already (the sweep runs once per process): run it in a
  // fresh child.
  const pid_t sweeper = fork();
  if (sweeper == 0) {
    try {
      World::Open(Simple("tjunction", {"w_in", "e_out"}), 1);
    } catch (...) {
      _exit(2);
    }
    _exit(0);
  }
  waitpid(sweeper, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  fs::remove_all(live);
}

TEST(World, BadInputErrorsNameFileAndField) {
  EXPECT_THAT(OpenError(Simple("tjunction", {"w_in", "nowhere"})),
              HasSubstr("test.yaml: ego.route[1]: unknown edge 'nowhere'"));
  EXPECT_THAT(OpenError(Simple("tjunction", {"w_in", "w_out"})),
              HasSubstr("test.yaml: ego.route: no connection from edge 'w_in' to edge 'w_out'"));
  const std::string beyond = OpenError(Simple("tjunction", {"w_in", "e_out"}, 500.0));
  EXPECT_THAT(beyond,
              HasSubstr("ego.start.position_m: 500 m puts the ego's front beyond lane 'w_in_0'"));
  EXPECT_THAT(beyond, ::testing::ContainsRegex("lane 'w_in_0' \\([0-9]+(\\.[0-9]{1,2})? m long"));
  // Above the lane's limit SUMO refuses the ego's departure (reactive runs, the human's log):
  // refused in every mode, naming the field and the limit (w_in_0: 13.89 m/s).
  EXPECT_THAT(OpenError(Simple("tjunction", {"w_in", "e_out"}, 20.0, 14.5)),
              HasSubstr("test.yaml: ego.start.speed_mps: 14.5 m/s is above the speed limit of lane "
                        "'w_in_0' (13.89 m/s)"));
  EXPECT_EQ(OpenError(Simple("tjunction", {"w_in", "e_out"}, 20.0, 13.89)), "no error");
  scenarios::ScenarioSpec lanes = Simple("tjunction", {"w_in", "e_out"});
  lanes.ego.start_lane_index = 3;
  EXPECT_THAT(OpenError(lanes), HasSubstr("ego.start.lane: edge 'w_in' has 1 lanes"));
  scenarios::ScenarioSpec flow = Simple("tjunction", {"w_in", "e_out"});
  flow.flows.push_back({"w_in", "mars", 100.0, 0.0, 100.0, "car", "best", "max"});
  EXPECT_THAT(OpenError(flow), HasSubstr("traffic.flows[0].to: unknown edge 'mars'"));
  const fs::path bad = fs::temp_directory_path() / "wrft_bad.net.xml";
  std::ofstream(bad) << "<net version=\"9.9\"><edge id=\"w_in\" from=\"a\" to=\"b\"><lane";
  scenarios::ScenarioSpec broken = Simple("tjunction", {"w_in"});
  broken.network_path = bad.string();
  const std::string why = OpenError(broken);
  EXPECT_THAT(why, HasSubstr("could not load network"));
  EXPECT_THAT(why, HasSubstr("newer than 1.15"));
  // A route file SUMO refuses: the message names the field and the file.
  const fs::path routes = fs::temp_directory_path() / "wrft_bad.rou.xml";
  std::ofstream(routes) << "<routes><vehicle id=\"v\" depart=\"0\"><route edges=\"w_in nowhere\"/>"
                           "</vehicle></routes>";
  scenarios::ScenarioSpec routed = Simple("tjunction", {"w_in", "e_out"});
  routed.route_files = {routes.string()};
  const std::string routed_why = OpenError(routed);
  EXPECT_THAT(routed_why, HasSubstr("traffic.route_files: " + routes.string()));
  EXPECT_THAT(routed_why, HasSubstr("'nowhere'"));
  scenarios::ScenarioSpec missing = Simple("tjunction", {"w_in"});
  missing.network_path = "/nonexistent/x.net.xml";
  EXPECT_THAT(OpenError(missing), HasSubstr("does not exist"));
  // Event ids are checked before SUMO sees them (its own message names no file or field).
  scenarios::ScenarioSpec stopped = Simple("tjunction", {"w_in", "e_out"});
  stopped.events.push_back({"stopped_vehicle", 1.0, "nowhere_0", 10.0, 1e9, "", "", ""});
  EXPECT_THAT(OpenError(stopped), HasSubstr("test.yaml: events[0].lane 'nowhere_0': unknown edge"));
  stopped.events[0].lane = "w_in_7";
  EXPECT_THAT(OpenError(stopped), HasSubstr("events[0].lane: 'w_in_7' is not a car lane of edge"));
  // A position off the event's lane (SUMO's own "Invalid departure position." names nothing).
  stopped.events[0].lane = "w_in_0";
  stopped.events[0].position_m = 2000.0;
  EXPECT_THAT(OpenError(stopped),
              HasSubstr("test.yaml: events[0].position_m: 2000 m is not on lane 'w_in_0' (0 .. "));
  scenarios::ScenarioSpec light = Simple("tjunction", {"w_in", "e_out"});
  light.events.push_back({"red_light", 1.0, "", 0.0, 5.0, "no_such_tls", "", ""});
  EXPECT_THAT(OpenError(light), HasSubstr("events[0].tls: unknown traffic light 'no_such_tls'"));
  // An empty XML file and a folder as the network.
  const fs::path empty = fs::temp_directory_path() / "wrft_empty.net.xml";
  std::ofstream(empty) << "<net/>";
  scenarios::ScenarioSpec hollow = Simple("tjunction", {"w_in"});
  hollow.network_path = empty.string();
  EXPECT_THAT(OpenError(hollow), HasSubstr("holds no edges"));
  hollow.network_path = fs::temp_directory_path().string();
  EXPECT_THAT(OpenError(hollow), HasSubstr("is not a regular file"));
  // After all those failures a World still opens.
  EXPECT_NO_THROW(World::Open(Simple("tjunction", {"w_in", "e_out"}), 1));
}

}  // namespace
}  // namespace wrft::harness

namespace wrft::harness {
namespace {

TEST(AgentFutures, RecordingMatchesAnEgoFreeRunAndSlicesIntoTracks) {
  const scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios.front();
  const TrafficRecording rec = RecordTraffic(s, s.seed, 5.0);
  ASSERT_EQ(rec.steps.size(), static_cast<size_t>(std::lround((s.duration_s + 5.0) / 0.1)) + 1);
  ASSERT_FALSE(rec.steps[10].empty());
  const std::vector<scoring::AgentTrack> tracks = FuturesFromRecording(rec, 10, 50);
  ASSERT_EQ(tracks.size(), rec.steps[10].size());
  for (const scoring::AgentTrack& t : tracks) {
    ASSERT_EQ(t.steps.size(), 51u);
    ASSERT_TRUE(t.steps[0].has_value());
  }
  // Sample k of a track is that agent in recording step 10 + k.
  const AgentBox& a = rec.steps[10][0];
  EXPECT_EQ(tracks[0].id, a.id);
  EXPECT_EQ(tracks[0].steps[0]->X_W_center.x, a.X_W_center.x);
  for (const AgentBox& b : rec.steps[30]) {
    if (b.id == a.id) {
      EXPECT_EQ(tracks[0].steps[20]->X_W_center.x, b.X_W_center.x);
    }
  }
  // The recording is deterministic: the same scenario and seed record the same traffic.
  const TrafficRecording again = RecordTraffic(s, s.seed, 5.0);
  ASSERT_EQ(again.steps.size(), rec.steps.size());
  EXPECT_EQ(again.steps.back().size(), rec.steps.back().size());
  WorldSnapshot last_again, last;
  last_again.agents = again.steps.back();
  last.agents = rec.steps.back();
  EXPECT_EQ(Flatten(last_again), Flatten(last));
}

// A fork in a child process and a fork by save / replay / restore give the same futures, bit for
// bit, and both leave the World exactly as it was (every smoke scenario, forks 2 s and 6 s in).
TEST(AgentFutures, ProcessForkEqualsReplayFork) {
  size_t signals_compared = 0;
  for (const scenarios::ScenarioSpec& s : scenarios::LoadSuite("smoke").scenarios) {
    SCOPED_TRACE(s.name);
    std::unique_ptr<World> world = World::Open(s, s.seed);
    RouteFollower follower(*world, std::max(3.0, s.ego.start_speed_mps));
    size_t compared = 0;
    for (int i = 1; i <= 60; ++i) {
      follower.Advance(*world, 0.1);
      world->Step();
      if (i != 20 && i != 60) continue;
      const Pose2 X = world->Snapshot().ego.X_W_rear_axle;
      const double v = world->Snapshot().ego.velocity_body_mps.x;
      auto pose = [&](double t) { return X * Pose2{v * t, 0.0, 0.0}; };
      auto speed = [&](double) { return v; };
      const std::vector<double> before = Flatten(world->Snapshot());
      ForkMethod used = ForkMethod::kReplay;
      std::vector<std::vector<TrafficLightLink>> lights_process, lights_replay;
      const auto by_process = ReactiveFutures(*world, pose, speed, 50, ForkMethod::kProcess, &used,
                                              &lights_process);
      EXPECT_EQ(used, ForkMethod::kProcess) << "fell back to replay";
      EXPECT_EQ(Flatten(world->Snapshot()), before);
      const auto by_replay =
          ReactiveFutures(*world, pose, speed, 50, ForkMethod::kReplay, nullptr, &lights_replay);
      EXPECT_EQ(Flatten(world->Snapshot()), before);
      ASSERT_EQ(lights_process.size(), 51u);
      ASSERT_EQ(lights_replay.size(), 51u);
      for (size_t k = 0; k < 51; ++k) {
        ASSERT_EQ(lights_process[k].size(), lights_replay[k].size()) << k;
        for (size_t l = 0; l < lights_process[k].size(); ++l) {
          EXPECT_EQ(lights_process[k][l].connector_lane_id, lights_replay[k][l].connector_lane_id);
          EXPECT_EQ(lights_process[k][l].state, lights_replay[k][l].state) << k;
          ++signals_compared;
        }
      }
      ASSERT_EQ(by_process.size(), by_replay.size());
      for (size_t a = 0; a < by_process.size(); ++a) {
        ASSERT_EQ(by_process[a].id, by_replay[a].id);
        ASSERT_EQ(by_process[a].steps.size(), 51u);
        for (size_t k = 0; k < 51; ++k) {
          const auto& p = by_process[a].steps[k];
          const auto& r = by_replay[a].steps[k];
          ASSERT_EQ(p.has_value(), r.has_value()) << by_process[a].id << " step " << k;
          if (!p) continue;
          EXPECT_EQ(std::memcmp(&*p, &*r, sizeof *p), 0) << by_process[a].id << " step " << k;
          ++compared;
        }
      }
    }
    EXPECT_GT(compared, 50u);  // real traffic was compared
  }
  EXPECT_GT(signals_compared, 100u);  // the red-light scenario's signals went through the fork
}

TEST(AgentFutures, ReactiveForkLeavesTheWorldAsItWas) {
  const scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios.front();
  std::unique_ptr<World> world = World::Open(s, s.seed);
  for (int i = 0; i < 10; ++i) world->Step();
  const std::vector<double> before = Flatten(world->Snapshot());
  const Pose2 X = world->Snapshot().ego.X_W_rear_axle;
  const double v = world->Snapshot().ego.velocity_body_mps.x;
  const std::vector<scoring::AgentTrack> futures = ReactiveFutures(
      *world,
      [&](double t) {
        return X * Pose2{v * t, 0.0, 0.0};
      },
      [&](double) { return v; });
  ASSERT_FALSE(futures.empty());
  EXPECT_EQ(futures[0].steps.size(), 51u);
  EXPECT_TRUE(futures[0].steps[50].has_value() || futures[0].steps[0].has_value());
  EXPECT_EQ(Flatten(world->Snapshot()), before);
}

}  // namespace
}  // namespace wrft::harness

namespace wrft::harness {
namespace {

scenarios::ScenarioSpec FamilyScenario(const std::string& family) {
  return scenarios::LoadFamilyFile(scenarios::ScenariosDir() + "/families/" + family + ".yaml", 1)
      .front();
}

// Follows the route for `seconds`, calling check(world) after every step.
void Drive(World& world, double seconds, const std::function<void(World&)>& check = {}) {
  RouteFollower follower(world, std::max(3.0, world.scenario().ego.start_speed_mps * 0.5));
  for (int i = 0; i < static_cast<int>(std::lround(seconds / 0.1)); ++i) {
    follower.Advance(world, 0.1);
    world.Step();
    if (check) check(world);
  }
}

TEST(ScenarioEvents, RedLightStoppedVehicleCutInAndPedestrianHappen) {
  {
    std::unique_ptr<World> world = World::Open(FamilyScenario("red_light"), 1);
    Drive(*world, 1.0);
    int red = 0;
    for (const TrafficLightLink& l : world->Snapshot().traffic_lights) red += l.state == 'r';
    EXPECT_EQ(red, static_cast<int>(world->Snapshot().traffic_lights.size()));
    EXPECT_GT(red, 0);
  }
  {
    std::unique_ptr<World> world = World::Open(FamilyScenario("stopped_vehicle"), 1);
    Drive(*world, 3.0);
    bool found = false;
    for (const AgentBox& a : world->Snapshot().agents) {
      if (a.id != "event0") continue;
      found = true;
      EXPECT_LT(a.SpeedMps(), 0.01);
    }
    EXPECT_TRUE(found);
  }
  {
    const scenarios::ScenarioSpec s = FamilyScenario("cut_in");
    std::unique_ptr<World> world = World::Open(s, s.seed);
    std::string cutter;
    Drive(*world, s.events[0].time_s + 6.0, [&](World&) {
      if (!cutter.empty()) return;
      for (const std::string& v : libsumo::Vehicle::getIDList()) {
        if (v != "ego" && libsumo::Vehicle::getLaneChangeMode(v) == 0) cutter = v;
      }
    });
    ASSERT_FALSE(cutter.empty()) << "no vehicle was told to cut in";
    EXPECT_EQ(libsumo::Vehicle::getLaneIndex(cutter), libsumo::Vehicle::getLaneIndex("ego"));
  }
  {
    const scenarios::ScenarioSpec s = FamilyScenario("pedestrian_crossing");
    std::unique_ptr<World> world = World::Open(s, s.seed);
    bool walking = false;
    Drive(*world, s.events[0].time_s + 2.0, [&](World& w) {
      for (const AgentBox& a : w.Snapshot().agents) {
        walking = walking || (a.id == "event0" && a.cls == AgentClass::kPedestrian);
      }
    });
    EXPECT_TRUE(walking);
  }
}

// A standing car stands where and when the scenario says, in both SUMO worlds, even 96 m ahead
// of an ego at 19 m/s: SUMO's own insertion checks, which wrft used to go through, kept it
// waiting while the follower (an IDM ego wants about 105 m to a standing car at that speed) could
// not brake for it, and SUMO placed it next to the ego 6.5-7 s late. A spot another vehicle
// stands on fails the scenario with the event's name.
TEST(ScenarioEvents, StoppedVehicleStandsFromItsTimeInBothWorldsOrFailsTheScenario) {
  scenarios::ScenarioSpec s = Simple("rural_curvy", {"east"}, 60.0, 19.0);
  s.warmup_s = 2.0;
  s.events.push_back({"stopped_vehicle", 0.5, "east_0", 160.0, 1e9, "", "", ""});
  for (const bool sumo_drives : {false, true}) {
    SCOPED_TRACE(sumo_drives ? "SUMO's ego" : "wrft's ego");
    WorldOptions options;
    options.ego_driven_by_sumo = sumo_drives;
    std::unique_ptr<World> world = World::Open(s, 3, options);
    double first_seen_s = -1.0;
    for (int i = 0; i < 20 && first_seen_s < 0.0; ++i) {
      world->Step();
      for (const AgentBox& a : world->Snapshot().agents) {
        if (a.id != "event0") continue;
        first_seen_s = world->TimeS();
        EXPECT_LT(a.SpeedMps(), 0.01);
        const Pose2& ego = world->Ego().X_W_rear_axle;  // about 87 m behind it along the road
        EXPECT_GT(std::hypot(a.X_W_center.x - ego.x, a.X_W_center.y - ego.y), 60.0);
      }
    }
    // It departs in the step after the event's (RunEvents sees it at 0.5 s).
    EXPECT_NEAR(first_seen_s, 0.6, 1e-6);
  }
  // On the ego's own spot (its front bumper is at 64 m; nobody drives it here): SUMO keeps the
  // car waiting, and after 2 s of that the scenario fails.
  s.events[0].position_m = 63.0;
  s.events[0].time_s = 0.0;
  std::unique_ptr<World> world = World::Open(s, 3);
  std::string why;
  int steps = 0;
  try {
    for (; steps < 40; ++steps) world->Step();
  } catch (const std::exception& e) {
    why = e.what();
  }
  EXPECT_EQ(steps, 21);  // the step that reaches 2.2 s: 0.1 s (due) + 2 s of waiting, and one more
  EXPECT_THAT(why, HasSubstr("test.yaml: events[0] (stopped_vehicle at 0 s): SUMO could not "
                             "place the car at 63 m on lane 'east_0'"));
}

TEST(ScenarioEvents, ShippedScenariosHaveTraffic) {
  for (const scenarios::ScenarioSpec& s : scenarios::LoadSuite("smoke").scenarios) {
    std::unique_ptr<World> world = World::Open(s, s.seed);
    Drive(*world, 1.0);
    EXPECT_GE(world->Snapshot().agents.size(), 3u) << s.name;
  }
}

}  // namespace
}  // namespace wrft::harness

namespace wrft::harness {
namespace {

TEST(AgentFutures, ReactiveFutureEqualsWhatThenHappens) {
  const scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios.front();
  std::unique_ptr<World> world = World::Open(s, s.seed);
  for (int i = 0; i < 15; ++i) world->Step();
  const Pose2 X = world->Snapshot().ego.X_W_rear_axle;
  const double v = world->Snapshot().ego.velocity_body_mps.x;
  auto pose_at = [&](double t) { return X * Pose2{v * t, 0.0, 0.0}; };
  const std::vector<scoring::AgentTrack> futures = ReactiveFutures(
      *world, pose_at, [&](double) { return v; }, 30);
  // Now drive the same plan for real: every agent is where the fork said it would be.
  std::map<std::string, AgentBox> last;
  for (int k = 1; k <= 30; ++k) {
    world->ApplyEgo(pose_at(0.1 * k), v);
    world->Step();
  }
  for (const AgentBox& a : world->Snapshot().agents) last[a.id] = a;
  int compared = 0;
  for (const scoring::AgentTrack& t : futures) {
    if (!t.steps[30] || !last.count(t.id)) continue;
    EXPECT_EQ(t.steps[30]->X_W_center.x, last[t.id].X_W_center.x) << t.id;
    EXPECT_EQ(t.steps[30]->X_W_center.y, last[t.id].X_W_center.y) << t.id;
    ++compared;
  }
  EXPECT_GT(compared, 5);
}

// The fork's signals are the signals that then show (reactive mode's red lights per frame).
TEST(AgentFutures, ReactiveForkSignalsEqualWhatThenShows) {
  scenarios::ScenarioSpec s;
  for (const scenarios::ScenarioSpec& c : scenarios::LoadSuite("smoke").scenarios)
    if (c.family == "red_light") s = c;
  ASSERT_EQ(s.family, "red_light");
  // The first signal change (with the ego waiting at its start), so that the fork spans one.
  auto signal_string = [](const World& w) {
    std::string states;
    for (const TrafficLightLink& l : w.Snapshot().traffic_lights) states += l.state;
    return states;
  };
  int change = -1;
  {
    std::unique_ptr<World> probe = World::Open(s, s.seed);
    const Pose2 X0 = probe->Snapshot().ego.X_W_rear_axle;
    const std::string first = signal_string(*probe);
    for (int k = 1; k <= 900 && change < 0; ++k) {
      probe->ApplyEgo(X0, 0.0);
      probe->Step();
      if (signal_string(*probe) != first) change = k;
    }
  }
  ASSERT_GT(change, 0) << "no signal change in 90 s";
  std::unique_ptr<World> world = World::Open(s, s.seed);
  const Pose2 X = world->Snapshot().ego.X_W_rear_axle;
  for (int k = 0; k < std::max(0, change - 25); ++k) {
    world->ApplyEgo(X, 0.0);
    world->Step();
  }
  auto pose_at = [&](double) { return X; };  // the ego waits where it is
  std::vector<std::vector<TrafficLightLink>> forked;
  ReactiveFutures(*world, pose_at, [](double) { return 0.0; }, 50, ForkMethod::kProcess, nullptr,
                  &forked);
  ASSERT_EQ(forked.size(), 51u);
  std::set<std::string> states_seen;
  for (int k = 0; k <= 50; ++k) {
    if (k > 0) {
      world->ApplyEgo(X, 0.0);
      world->Step();
    }
    const std::vector<TrafficLightLink> now = world->Snapshot().traffic_lights;
    ASSERT_EQ(now.size(), forked[k].size()) << k;
    std::string states;
    for (size_t l = 0; l < now.size(); ++l) {
      EXPECT_EQ(now[l].connector_lane_id, forked[k][l].connector_lane_id);
      EXPECT_EQ(now[l].state, forked[k][l].state) << "step " << k;
      states += now[l].state;
    }
    states_seen.insert(states);
  }
  EXPECT_GE(states_seen.size(), 2u);  // the signals changed inside the fork's horizon
}

}  // namespace
}  // namespace wrft::harness

namespace wrft::harness {
namespace {

// Non-reactive mode relies on this: with the ego absent from SUMO, a run reproduces the
// recording exactly, whatever the ego does.
TEST(AgentFutures, EgoFreeRunReproducesTheRecording) {
  const scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios.front();
  const TrafficRecording rec = RecordTraffic(s, s.seed, 5.0);
  WorldOptions options;
  options.ego_in_sumo = false;
  std::unique_ptr<World> world = World::Open(s, s.seed, options);
  const Pose2 X = world->Snapshot().ego.X_W_rear_axle;
  for (int k = 1; k <= 60; ++k) {
    world->ApplyEgo(X * Pose2{0.0, 0.3 * k, 0.2}, 0.0);  // the ego wanders: it must not matter
    world->Step();
    WorldSnapshot snap = world->Snapshot();
    WorldSnapshot logged;
    logged.agents = rec.steps[k];
    snap.time_s = 0.0;
    snap.ego = EgoState();
    EXPECT_EQ(Flatten(snap), Flatten(logged)) << "step " << k;
  }
}

}  // namespace
}  // namespace wrft::harness
