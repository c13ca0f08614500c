// Golden NAVSIM v2.2 (EPDMS) cases on scenes built here: one per new or changed metric, each
// asserting the value NAVSIM's rules give, and the EPDMS formula over a window's columns.
#include "scoring/epdms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scoring/pdm_closed.h"
#include "scoring/pdm_scorer.h"
#include "tests/scoring/scene_builder.h"

namespace wrft::scoring {
namespace {

using testing::ConstantSpeedPlan;
using testing::ConstantVelocityAgent;
using testing::kLane0CenterY;
using testing::StraightRoadScene;

using testing::ScoreOne;

// 41 states along y = lane 0's center at 10 m/s; `lateral_at(k)` moves state k sideways (the
// rear axle and so the box center, heading 0).
template <typename F>
std::vector<SimState> StraightStates(F&& lateral_at, double speed_mps = 10.0) {
  std::vector<SimState> states(41);
  for (int k = 0; k < 41; ++k) {
    states[k].x_m = speed_mps * 0.1 * k;
    states[k].y_m = kLane0CenterY + lateral_at(k);
    states[k].vx_mps = speed_mps;
  }
  return states;
}

// A calm history: `now`'s state at -1.5, -1.0, -0.5 and 0 s, driving along x at 10 m/s to reach
// x = 0 now.
std::vector<EgoState> TenMpsHistory(const EgoState& now) {
  std::vector<EgoState> history;
  for (int f = 0; f < 4; ++f) {
    EgoState e = now;
    e.time_s = -1.5 + 0.5 * f;
    e.X_W_rear_axle.x = 10.0 * e.time_s;
    history.push_back(e);
  }
  return history;
}

// A lane connector polygon across lane 0 at x in [x0, x1].
Lane ConnectorAcrossLane0(const std::string& id, double x0, double x1) {
  Lane c;
  c.id = id;
  c.road_segment_id = ":junction_0";
  c.is_connector = true;
  c.centerline = {{x0, kLane0CenterY}, {x1, kLane0CenterY}};
  c.width_m = 3.5;
  c.polygon.ring = {{x0, -3.5}, {x1, -3.5}, {x1, 0.0}, {x0, 0.0}};
  return c;
}

TEST(Epdms, DrivingThroughARedConnectorFailsTrafficLightCompliance) {
  ScoringScene scene = StraightRoadScene(10.0);
  scene.map.lanes.push_back(ConnectorAcrossLane0(":junction_0_0", 20.0, 30.0));
  scene.map.IndexLanes();
  const ProposalScore green = ScoreOne(scene, ConstantSpeedPlan(10.0));
  EXPECT_EQ(green.v2.tlc, 1.0);
  scene.red_light_lane_ids = {":junction_0_0"};
  // Off the ego's route (a crossing movement's connector it drives over on green) a red light is
  // no violation: NAVSIM's observation keeps only the red connectors of its route_lane_dict.
  EXPECT_EQ(ScoreOne(scene, ConstantSpeedPlan(10.0)).v2.tlc, 1.0);
  scene.route.lane_ids.push_back(":junction_0_0");
  const ProposalScore red = ScoreOne(scene, ConstantSpeedPlan(10.0));
  EXPECT_EQ(red.v2.tlc, 0.0);
  EXPECT_EQ(red.v2.epdms, 0.0);
  // The front bumper (rear axle + 4.049 m) touches x = 20 when the rear axle is at 15.951 m.
  EXPECT_EQ(red.v2.red_light_step, 16);
  EXPECT_EQ(red.nc, 1.0);  // PDMS (v1.1) knows nothing of lights
  EXPECT_GT(red.pdms, 0.9);
  // Red only from the frame at 3.5 s: the ego's rear (rear axle - 1.127 m) is past 30 m by then.
  scene.red_light_lane_ids.clear();
  scene.red_light_lane_ids_per_frame = {{}, {}, {}, {}, {}, {}, {}, {":junction_0_0"}};
  EXPECT_EQ(ScoreOne(scene, ConstantSpeedPlan(10.0)).v2.tlc, 1.0);
  // Red from the frame at 2.5 s: the box still covers x = 25 .. 29.05.
  scene.red_light_lane_ids_per_frame = {{}, {}, {}, {}, {}, {":junction_0_0"}};
  EXPECT_EQ(ScoreOne(scene, ConstantSpeedPlan(10.0)).v2.red_light_step, 25);
}

// PDM-Closed judges its own proposals as NAVSIM's does: without the ego's history (so HC is 1
// for them all) and with the signals of now held over its horizon; the scene's scorer, which
// judges a policy's plan, uses both.
TEST(Epdms, PdmClosedsOwnScorerHasNoHistoryAndHoldsTheSignalsOfNow) {
  ScoringScene scene = StraightRoadScene(10.0);
  scene.map.lanes.push_back(ConnectorAcrossLane0(":junction_0_0", 20.0, 30.0));
  scene.map.IndexLanes();
  scene.route.lane_ids.push_back(":junction_0_0");
  scene.ego_history = TenMpsHistory(scene.ego);  // braking at 6 m/s^2 until 0.5 s ago
  for (int f = 0; f < 3; ++f) scene.ego_history[f].acceleration_body_mps2.x = -6.0;
  scene.red_light_lane_ids_per_frame = {{}, {}, {}, {}, {}, {":junction_0_0"}};  // red from 2.5 s
  const std::vector<SimState> states = StraightStates([](int) { return 0.0; });
  {
    const PdmScorer scorer(scene);
    const ProposalScore judged = scorer.EvaluateStates(states);
    EXPECT_EQ(judged.v2.hc, 0.0);
    EXPECT_EQ(judged.v2.tlc, 0.0);
    const ProposalScore own = scorer.WithAgents(scene.agents)->EvaluateStates(states);
    EXPECT_EQ(own.v2.hc, 1.0);
    EXPECT_EQ(own.v2.tlc, 1.0);  // green now, and held
  }
  scene.red_light_lane_ids_per_frame = {{":junction_0_0"}, {}};  // red now, green from 0.5 s
  const PdmScorer scorer(scene);
  EXPECT_EQ(scorer.EvaluateStates(states).v2.tlc, 1.0);  // past it by the time the box gets there
  EXPECT_EQ(scorer.WithAgents(scene.agents)->EvaluateStates(states).v2.tlc, 0.0);  // held red
}

TEST(Epdms, LaneKeepingFailsAtTwentySamplesOffTheCenterlineNotNineteen) {
  const ScoringScene scene = StraightRoadScene(10.0);
  const PdmScorer scorer(scene);
  auto off_for = [](int samples) {
    return [samples](int k) { return k >= 10 && k < 10 + samples ? 0.6 : 0.0; };
  };
  const ProposalScore twenty = scorer.EvaluateStates(StraightStates(off_for(20)));
  EXPECT_EQ(twenty.v2.lk, 0.0);
  EXPECT_EQ(twenty.v2.lane_departure_step, 29);
  EXPECT_EQ(scorer.EvaluateStates(StraightStates(off_for(19))).v2.lk, 1.0);
  // 0.5 m is not beyond the bound.
  EXPECT_EQ(scorer.EvaluateStates(StraightStates([](int) { return 0.5; })).v2.lk, 1.0);
}

TEST(Epdms, LaneKeepingSkipsSamplesInsideAnIntersection) {
  ScoringScene scene = StraightRoadScene(10.0);
  // Box centers of states 10 .. 29 are at x = 11.461 .. 30.461.
  scene.map.intersections.push_back({"junction", {{{11.0, -10.0}, {31.0, -10.0}, {31.0, 10.0},
                                                   {11.0, 10.0}}}});
  const PdmScorer scorer(scene);
  auto off = [](int k) { return k >= 10 && k < 30 ? 0.6 : 0.0; };
  EXPECT_EQ(scorer.EvaluateStates(StraightStates(off)).v2.lk, 1.0);
  // Skipped samples do not reset the count: 10 off before the intersection and 10 after it.
  auto split = [](int k) { return (k >= 0 && k < 10) || (k >= 30 && k < 40) ? 0.6 : 0.0; };
  EXPECT_EQ(scorer.EvaluateStates(StraightStates(split)).v2.lk, 0.0);
}

TEST(Epdms, TtcCountsOnlyStepsWhoseLookaheadStaysInTheHorizon) {
  ScoringScene scene = StraightRoadScene(10.0);
  // A stopped car whose rear is at 47.75 m: the 0.9 s lookahead box reaches it first at step 35.
  scene.agents.push_back(
      ConstantVelocityAgent("parked", AgentClass::kCar, {50.0, kLane0CenterY, 0.0}, {0.0, 0.0}));
  const PdmScorer scorer(scene);
  const ProposalScore s = scorer.EvaluateStates(StraightStates([](int) { return 0.0; }));
  EXPECT_EQ(s.ttc, 0.0);
  EXPECT_EQ(s.ttc_violation_step, 35);
  EXPECT_EQ(s.v2.ttc, 1.0);
  EXPECT_EQ(s.nc, 1.0);
}

TEST(Epdms, HistoryThatBreaksAComfortBoundFailsHistoryComfort) {
  ScoringScene scene = StraightRoadScene(10.0);
  EXPECT_EQ(ScoreOne(scene, ConstantSpeedPlan(10.0)).v2.hc, 1.0);  // no history
  scene.ego_history = TenMpsHistory(scene.ego);  // a calm history: 10 m/s for 1.5 s
  EXPECT_EQ(ScoreOne(scene, ConstantSpeedPlan(10.0)).v2.hc, 1.0);
  // The same history braking at 6 m/s^2 (beyond -4.05) until 0.5 s ago.
  for (int f = 0; f < 3; ++f) scene.ego_history[f].acceleration_body_mps2.x = -6.0;
  const ProposalScore s = ScoreOne(scene, ConstantSpeedPlan(10.0));
  EXPECT_EQ(s.v2.hc, 0.0);
  EXPECT_FALSE(s.v2.history_comfort.checks[0].passed);
  EXPECT_EQ(s.comfort, 1.0);  // v1.1's comfort looks at the plan alone
}

TEST(Epdms, HistorySamplesAreNavsimsFourteen) {
  std::vector<EgoState> history(4);
  for (int f = 0; f < 4; ++f) {
    history[f].time_s = -1.5 + 0.5 * f;
    history[f].X_W_rear_axle = {10.0 * history[f].time_s, 0.0, 0.0};
    history[f].velocity_body_mps = {10.0, 0.0};
  }
  const std::vector<SimState> h = HistoryStates(history, 0.1);
  ASSERT_EQ(h.size(), 14u);
  EXPECT_NEAR(h.front().x_m, -15.0, 1e-9);
  EXPECT_NEAR(h.back().x_m, -2.0, 1e-9);  // -0.2 s; the -0.1 s sample is dropped
  EXPECT_TRUE(HistoryStates({history[3]}, 0.1).empty());
}

TEST(Epdms, ExtendedComfortComparesThePlanWithThePreviousOne) {
  const ScorerConfig config;
  auto with_accel = [](double ax) {
    std::vector<SimState> s = StraightStates([](int) { return 0.0; });
    for (SimState& st : s) st.ax_mps2 = ax;
    return s;
  };
  const std::vector<SimState> previous = with_accel(0.0);
  EXPECT_EQ(TwoFrameExtendedComfort(with_accel(0.5), previous, 0.5, config), 1.0);
  EXPECT_EQ(TwoFrameExtendedComfort(with_accel(0.7), previous, 0.5, config), 1.0);  // inclusive
  EXPECT_EQ(TwoFrameExtendedComfort(with_accel(0.75), previous, 0.5, config), 0.0);
  EXPECT_TRUE(std::isnan(TwoFrameExtendedComfort(with_accel(0.0), {}, 0.5, config)));
  EXPECT_TRUE(std::isnan(TwoFrameExtendedComfort(with_accel(0.0), previous, 0.6, config)));
  // A yaw rate of 0.2 rad/s where the previous plan had none.
  std::vector<SimState> turning = with_accel(0.0);
  for (int k = 0; k < 41; ++k) turning[k].heading_rad = 0.2 * 0.1 * k;
  EXPECT_EQ(TwoFrameExtendedComfort(turning, previous, 0.5, config), 0.0);
}

TEST(Epdms, EpdmsIsTheFormulaOfItsColumns) {
  ScoringScene scene = StraightRoadScene(10.0);
  scene.agents.push_back(ConstantVelocityAgent("ahead", AgentClass::kCar,
                                               {30.0, kLane0CenterY, 0.0}, {6.0, 0.0}));
  const PdmScorer scorer(scene);
  const PdmClosedPlan reference = PlanPdmClosed(scorer);
  for (double speed : {4.0, 8.0, 12.0}) {
    ProposalScore s =
        scorer.ScorePlans(reference.reference, {ConstantSpeedPlan(speed)}, &reference.reference_v2)
            .at(0);
    const ExtendedScores& v = s.v2;
    const double m = v.nc * v.dac * v.ddc * v.tlc;
    EXPECT_DOUBLE_EQ(v.epdms, m * (5 * v.ep + 5 * v.ttc + 2 * v.lk + 2 * v.hc) / 14.0);
    s.v2.ec = 0.0;
    EXPECT_DOUBLE_EQ(scorer.CombineEpdms(s), m * (5 * v.ep + 5 * v.ttc + 2 * v.lk + 2 * v.hc) / 16.0);
  }
}

TEST(Epdms, ProgressIsRawOverTheBestMaskedProgressCappedAtOne) {
  const ScoringScene scene = StraightRoadScene(10.0);
  const PdmScorer scorer(scene);
  std::vector<ProposalScore> set(2);
  for (ProposalScore& p : set) {
    p.nc = p.dac = p.ttc = p.comfort = 1.0;
    p.v2 = ExtendedScores{};
    p.v2.nc = p.v2.dac = p.v2.ddc = p.v2.tlc = p.v2.lk = p.v2.hc = p.v2.ttc = 1.0;
  }
  set[0].progress_m = 20.0;
  set[1].progress_m = 30.0;
  set[1].nc = set[1].v2.nc = 0.0;  // the farther proposal collides: not the best masked one
  scorer.NormaliseProgress(&set);
  EXPECT_EQ(set[0].v2.ep, 1.0);
  EXPECT_EQ(set[1].v2.ep, 1.0);  // 30 / 20, capped
  EXPECT_EQ(set[1].ep, 0.0);     // v1.1 masks it
}

TEST(Epdms, HumanFilterLiftsWhatTheHumanFailsToo) {
  ProposalScore human, agent;
  human.v2.nc = 1.0;
  human.v2.dac = 0.0;  // the logged human left the drivable area here
  human.v2.ddc = 0.5;  // a human 0.5 does not trigger
  human.v2.tlc = human.v2.ep = human.v2.ttc = human.v2.lk = human.v2.hc = 1.0;
  agent.v2.nc = 1.0;
  agent.v2.dac = 0.0;
  agent.v2.ddc = 0.0;
  agent.dac = 0.0;
  ApplyHumanFilter(human, &agent);
  EXPECT_EQ(agent.v2.dac, 1.0);
  EXPECT_EQ(agent.v2.ddc, 0.0);
  EXPECT_EQ(agent.dac, 0.0);  // PDMS's column stays v1.1's
}

TEST(Epdms, OncomingMetresInsideAnIntersectionDoNotCountForDdc) {
  ScoringScene scene = StraightRoadScene(10.0);
  scene.route.lane_ids = {"road_0"};  // lane 1 is oncoming
  scene.ego.X_W_rear_axle.y = testing::kLane1CenterY;
  const ProposalScore outside = ScoreOne(scene, ConstantSpeedPlan(10.0));
  EXPECT_EQ(outside.ddc, 0.0);
  EXPECT_EQ(outside.v2.ddc, 0.0);
  scene.map.intersections.push_back(
      {"junction", {{{-10.0, -10.0}, {60.0, -10.0}, {60.0, 10.0}, {-10.0, 10.0}}}});
  const ProposalScore inside = ScoreOne(scene, ConstantSpeedPlan(10.0));
  EXPECT_EQ(inside.ddc, 0.0);     // v1.1 counts them
  EXPECT_EQ(inside.v2.ddc, 1.0);  // v2.2 does not
}

}  // namespace
}  // namespace wrft::scoring
