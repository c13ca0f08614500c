// Golden cases of nuPlan's closed-loop score per multiplier and weighted metric, and collision
// events, on a straight two-lane road built here.
#include "harness/eval/closed_loop_score.h"

#include <gtest/gtest.h>

#include "scoring/map_polygons.h"

namespace wrft::harness {
namespace {

// Lanes "road_0" (y in [-3.5, 0]) and "road_1" ([0, 3.5]) from x = -50 to 500, 15 m/s limit.
struct Road {
  Map map;
  scoring::MapIndex index;
  scoring::Path route;
  Road() {
    RoadSegment seg{"road", {}, {}};
    for (int i = 0; i < 2; ++i) {
      Lane lane;
      lane.id = "road_" + std::to_string(i);
      lane.road_segment_id = "road";
      const double yc = -1.75 + 3.5 * i;
      lane.centerline = {{-50.0, yc}, {500.0, yc}};
      lane.width_m = 3.5;
      lane.speed_limit_mps = 15.0;
      seg.lane_ids.push_back(lane.id);
      map.lanes.push_back(lane);
    }
    map.road_segments.push_back(seg);
    scoring::CompleteMapPolygons(map, "test road");
    Route r;
    r.edge_ids = {"road"};
    r.lane_ids = {"road_0", "road_1"};
    index = scoring::BuildMapIndex(map, r);
    route = scoring::Path(map.lanes[0].centerline);
  }
};

// 15 s at 10 Hz along y = lane 0's center, x(t) from `x_at`, heading `yaw`.
template <typename F>
EpisodeTrace Drive(F&& x_at, double y = -1.75, double yaw = 0.0) {
  EpisodeTrace t;
  for (int k = 0; k <= 150; ++k) {
    scoring::SimState s;
    s.x_m = x_at(0.1 * k);
    s.y_m = y;
    s.heading_rad = yaw;
    s.vx_mps = k == 0 ? (x_at(0.1) - x_at(0.0)) / 0.1 : (x_at(0.1 * k) - x_at(0.1 * (k - 1))) / 0.1;
    s.vx_mps = std::abs(s.vx_mps);
    t.ego.push_back(s);
    t.agents.emplace_back();
    t.expert.push_back({10.0 * 0.1 * k, -1.75, 0.0});  // the expert: 10 m/s, 150 m
  }
  return t;
}

ClosedLoopScore Score(const Road& road, const EpisodeTrace& t,
                      const std::vector<CollisionEvent>& events = {}) {
  return ScoreClosedLoop(t, events, road.map, road.index, road.route, scoring::VehicleParams());
}

TEST(ClosedLoopScore, DrivingLikeTheExpertScoresOne) {
  const Road road;
  const ClosedLoopScore s = Score(road, Drive([](double t) { return 10.0 * t; }));
  EXPECT_EQ(s.score, 1.0);
  EXPECT_NEAR(s.ego_progress_m, 150.0, 1e-9);
  EXPECT_NEAR(s.expert_progress_m, 150.0, 1e-9);
}

TEST(ClosedLoopScore, AtFaultCollisionsMultiplyByTarget) {
  const Road road;
  const EpisodeTrace t = Drive([](double t) { return 10.0 * t; });
  auto with = [&](std::vector<std::pair<CollisionTarget, bool>> list) {
    std::vector<CollisionEvent> events;
    for (auto [target, fault] : list) events.push_back({10, "a", target, fault, "front"});
    return Score(road, t, events).no_at_fault_collisions;
  };
  EXPECT_EQ(with({{CollisionTarget::kVehicle, false}}), 1.0);
  EXPECT_EQ(with({{CollisionTarget::kVehicle, true}}), 0.0);
  EXPECT_EQ(with({{CollisionTarget::kVru, true}}), 0.0);
  EXPECT_EQ(with({{CollisionTarget::kStatic, true}}), 0.5);
  EXPECT_EQ(with({{CollisionTarget::kStatic, true}, {CollisionTarget::kStatic, true}}), 0.0);
  // An at-fault collision also fails TTC at its step.
  EXPECT_EQ(Score(road, t, {{10, "a", CollisionTarget::kStatic, true, "front"}}).ttc_within_bound,
            0.0);
}

TEST(ClosedLoopScore, DrivableAreaAllowsThirtyCentimetres) {
  const Road road;
  // The road's right edge is y = -3.5; the ego's right side is 1.1485 m right of its center line.
  const double inside_by_02 = -3.5 + 1.1485 - 0.2, outside_by_04 = -3.5 + 1.1485 - 0.4;
  EXPECT_EQ(Score(road, Drive([](double t) { return 10.0 * t; }, inside_by_02))
                .drivable_area_compliance,
            1.0);
  EXPECT_EQ(Score(road, Drive([](double t) { return 10.0 * t; }, outside_by_04))
                .drivable_area_compliance,
            0.0);
}

TEST(ClosedLoopScore, MakingProgressNeedsAFifthOfTheExpertsProgress) {
  const Road road;
  const ClosedLoopScore slow = Score(road, Drive([](double t) { return 1.0 * t; }));  // 15 m
  EXPECT_NEAR(slow.progress_along_route, 0.1, 1e-9);
  EXPECT_EQ(slow.making_progress, 0.0);
  EXPECT_EQ(slow.score, 0.0);
  const ClosedLoopScore ok = Score(road, Drive([](double t) { return 2.5 * t; }));  // 37.5 m
  EXPECT_NEAR(ok.progress_along_route, 0.25, 1e-9);
  EXPECT_EQ(ok.making_progress, 1.0);
  EXPECT_NEAR(ok.score, (5 * 0.25 + 5 + 4 + 2) / 16.0, 1e-12);
}

TEST(ClosedLoopScore, DrivingAgainstTheLaneHalvesThenZeroes) {
  const Road road;
  // Reversing along lane 0 (heading 0, moving -x) from x = 200.
  EXPECT_EQ(Score(road, Drive([](double t) { return 200.0 - 1.0 * t; })).driving_direction_compliance,
            1.0);  // 1 m per second
  EXPECT_EQ(Score(road, Drive([](double t) { return 200.0 - 3.0 * t; })).driving_direction_compliance,
            0.5);  // 3.3 m in 1.1 s
  EXPECT_EQ(Score(road, Drive([](double t) { return 200.0 - 8.0 * t; })).driving_direction_compliance,
            0.0);
}

TEST(ClosedLoopScore, SpeedingIsIntegratedOverTheEpisode) {
  const Road road;
  // 17.23 m/s on a 15 m/s road: 2.23 m/s over the limit for all 15 s gives 0.
  const ClosedLoopScore s = Score(road, Drive([](double t) { return 17.23 * t; }));
  EXPECT_NEAR(s.speed_limit_compliance, 0.0, 1e-9);
  const ClosedLoopScore half = Score(road, Drive([](double t) { return (15.0 + 1.115) * t; }));
  // 1.115 m/s over the limit at all 151 samples of 0.1 s, over 15 s.
  EXPECT_NEAR(half.speed_limit_compliance, 1.0 - 1.115 * 151 * 0.1 / (2.23 * 15.0), 1e-9);
}

TEST(CollisionEvents, OneEventPerContactClassifiedAtFirstContact) {
  const Road road;
  EpisodeTrace t = Drive([](double t) { return 10.0 * t; });
  // A stopped car in lane 0 at x = 60 (rear at 57.75): the ego's front (rear axle + 4.049 m)
  // reaches it at x = 53.7, step 54; the boxes overlap from then on: one event, at fault.
  AgentBox parked;
  parked.id = "parked";
  parked.X_W_center = {60.0, -1.75, 0.0};
  parked.length_m = 4.5;
  parked.width_m = 1.8;
  for (auto& step : t.agents) step.push_back(parked);
  const std::vector<CollisionEvent> events =
      FindCollisionEvents(t, road.map, road.index, scoring::VehicleParams());
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].agent_id, "parked");
  EXPECT_TRUE(events[0].at_fault);
  EXPECT_EQ(events[0].kind, "stopped_track");
  EXPECT_EQ(events[0].step, 54);
  // A car driving into the ego from behind: not at fault.
  EpisodeTrace r = Drive([](double t) { return 10.0 * t; });
  for (size_t k = 0; k < r.agents.size(); ++k) {
    AgentBox rear;
    rear.id = "tailgater";
    rear.X_W_center = {-20.0 + 15.0 * 0.1 * k, -1.75, 0.0};
    rear.velocity_world_mps = {15.0, 0.0};
    r.agents[k].push_back(rear);
  }
  const std::vector<CollisionEvent> rear_events =
      FindCollisionEvents(r, road.map, road.index, scoring::VehicleParams());
  ASSERT_EQ(rear_events.size(), 1u);
  EXPECT_FALSE(rear_events[0].at_fault);
  EXPECT_EQ(rear_events[0].kind, "rear");
}

}  // namespace
}  // namespace wrft::harness
