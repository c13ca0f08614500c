// Golden PDMS cases on scenes built here; each asserts the exact sub-scores NAVSIM's rules give.
#include "scoring/pdm_scorer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "scoring/pdm_closed.h"
#include "tests/scoring/scene_builder.h"

namespace wrft::scoring {
namespace {

using testing::ConstantSpeedPlan;
using testing::ConstantVelocityAgent;
using testing::kLane0CenterY;
using testing::kLane1CenterY;
using testing::PlanFrom;
using testing::StraightRoadScene;

using testing::ScoreOne;

TEST(PdmScorer, StraightRoadAtConstantSpeedScoresOne) {
  const ScoringScene scene = StraightRoadScene(10.0);
  const ProposalScore s = ScoreOne(scene, ConstantSpeedPlan(10.0));
  ASSERT_TRUE(s.valid) << s.invalid_reason;
  EXPECT_EQ(s.nc, 1.0);
  EXPECT_EQ(s.dac, 1.0);
  EXPECT_EQ(s.ddc, 1.0);
  EXPECT_EQ(s.ttc, 1.0);
  EXPECT_EQ(s.comfort, 1.0);
  EXPECT_EQ(s.ep, 1.0);
  EXPECT_EQ(s.pdms, 1.0);
  EXPECT_NEAR(s.progress_m, 40.0, 1e-6);
  ASSERT_EQ(s.states.size(), 41u);
}

TEST(PdmScorer, DrivingIntoStoppedCarIsAtFault) {
  ScoringScene scene = StraightRoadScene(10.0);
  scene.agents.push_back(
      ConstantVelocityAgent("parked", AgentClass::kCar, {25.0, kLane0CenterY, 0.0}, {0.0, 0.0}));
  const ProposalScore s = ScoreOne(scene, ConstantSpeedPlan(10.0));
  EXPECT_EQ(s.nc, 0.0);
  EXPECT_EQ(s.pdms, 0.0);
  EXPECT_EQ(s.collision_agent_id, "parked");
  EXPECT_GT(s.collision_step, 0);
}

TEST(PdmScorer, StoppedEgoHitFromBehindIsNotAtFault) {
  ScoringScene scene = StraightRoadScene(0.0);
  scene.agents.push_back(ConstantVelocityAgent("tailgater", AgentClass::kCar,
                                               {-12.0, kLane0CenterY, 0.0}, {10.0, 0.0}));
  const ProposalScore s = ScoreOne(scene, ConstantSpeedPlan(0.0));
  ASSERT_TRUE(s.valid) << s.invalid_reason;
  EXPECT_EQ(s.nc, 1.0);
  EXPECT_EQ(s.collision_step, -1);
}

// An agent keeping pace beside the ego and drifting into it from the left at 1 m/s.
AgentTrack SideSwiper(double ego_lateral_m) {
  const double ego_top_y = kLane0CenterY + ego_lateral_m + 0.5 * 2.297;
  // Its right edge meets the ego's left side at t = 1 s.
  const double y0 = ego_top_y + 0.9 + 1.0;
  return ConstantVelocityAgent("swiper", AgentClass::kCar, {1.461, y0, 0.0}, {10.0, -1.0});
}

TEST(PdmScorer, SideSwipeInsideOneLaneIsNotAtFault) {
  ScoringScene scene = StraightRoadScene(10.0);
  scene.agents.push_back(SideSwiper(0.0));
  const ProposalScore s = ScoreOne(scene, ConstantSpeedPlan(10.0));
  EXPECT_EQ(s.nc, 1.0);
}

TEST(PdmScorer, SideSwipeWhileStraddlingLanesIsAtFault) {
  ScoringScene scene = StraightRoadScene(10.0);
  scene.ego.X_W_rear_axle.y = 0.0;  // on the lane divider
  scene.agents.push_back(SideSwiper(-kLane0CenterY));
  const ProposalScore s = ScoreOne(scene, ConstantSpeedPlan(10.0));
  EXPECT_EQ(s.nc, 0.0);
  EXPECT_EQ(s.collision_agent_id, "swiper");
}

TEST(PdmScorer, StaticObjectCollisionScoresHalf) {
  ScoringScene scene = StraightRoadScene(10.0);
  scene.agents.push_back(ConstantVelocityAgent("cone", AgentClass::kStaticObject,
                                               {25.0, kLane0CenterY, 0.0}, {0.0, 0.0}, 0.5, 0.5));
  const ProposalScore s = ScoreOne(scene, ConstantSpeedPlan(10.0));
  EXPECT_EQ(s.nc, 0.5);
  EXPECT_EQ(s.dac, 1.0);
  EXPECT_EQ(s.pdms, 0.5 * (5.0 * s.ep + 5.0 * s.ttc + 2.0 * s.comfort) / 12.0);
}

TEST(PdmScorer, LeavingDrivableAreaByThirtyCentimetresAtOneStep) {
  // The road ends 0.3 m short of where the front bumper is at t = 4 s (rear axle at 40 m).
  testing::RoadSpec road;
  road.x_end_m = 40.0 + 4.049 - 0.3;
  const ProposalScore off = ScoreOne(StraightRoadScene(10.0, road), ConstantSpeedPlan(10.0));
  EXPECT_EQ(off.dac, 0.0);
  EXPECT_EQ(off.off_road_step, 40);
  EXPECT_EQ(off.pdms, 0.0);
  road.x_end_m = 40.0 + 4.049 + 0.3;
  const ProposalScore on = ScoreOne(StraightRoadScene(10.0, road), ConstantSpeedPlan(10.0));
  EXPECT_EQ(on.dac, 1.0);
}

TEST(PdmScorer, ClosingOnStoppedCarWithoutContactViolatesTtc) {
  ScoringScene scene = StraightRoadScene(10.0);
  // A parked car whose rear is 22.5 m ahead of our front bumper. The plan brakes at 2.5 m/s^2
  // to a stop after 20 m. The LQR tracker lags a braking plan (1.75 m behind it at 4 s here, as
  // in NAVSIM), so the executed ego stops 0.75 m short: no contact, but with 1.2 m/s left the
  // ego box moved 0.9 s ahead overlaps the car.
  scene.agents.push_back(ConstantVelocityAgent("parked", AgentClass::kCar,
                                               {4.049 + 22.5 + 2.25, kLane0CenterY, 0.0}, {0, 0}));
  const ProposalScore s = ScoreOne(scene, PlanFrom([](double t) {
                                     return Pose2{10.0 * t - 1.25 * t * t, 0.0, 0.0};
                                   }));
  EXPECT_EQ(s.nc, 1.0);
  EXPECT_EQ(s.collision_step, -1);
  EXPECT_EQ(s.ttc, 0.0);
  EXPECT_GE(s.ttc_violation_step, 30);
}

TEST(PdmScorer, StoppingGivesZeroProgressWhenPdmClosedProgresses) {
  const ScoringScene scene = StraightRoadScene(0.0);
  const PdmScorer scorer(scene);
  const PdmClosedPlan reference = PlanPdmClosed(scorer);
  ASSERT_GT(reference.reference.progress_m, 5.0);
  const ProposalScore s = scorer.ScorePlans(reference.reference, {ConstantSpeedPlan(0.0)}).at(0);
  EXPECT_EQ(s.nc, 1.0);
  EXPECT_EQ(s.dac, 1.0);
  EXPECT_EQ(s.ep, 0.0);
}

TEST(PdmScorer, BothUnderFiveMetresGivesFullProgress) {
  ScoringScene scene = StraightRoadScene(0.0);
  // A parked car 3 m ahead of the bumper keeps PDM-Closed under 5 m.
  scene.agents.push_back(ConstantVelocityAgent("parked", AgentClass::kCar,
                                               {4.049 + 3.0 + 2.25, kLane0CenterY, 0.0}, {0, 0}));
  const PdmScorer scorer(scene);
  const PdmClosedPlan reference = PlanPdmClosed(scorer);
  ASSERT_LT(reference.reference.progress_m, 5.0);
  const ProposalScore s = scorer.ScorePlans(reference.reference, {ConstantSpeedPlan(0.0)}).at(0);
  EXPECT_EQ(s.nc, 1.0);
  EXPECT_EQ(s.ep, 1.0);
}

TEST(PdmScorer, EmergencyStopFailsComfort) {
  // 10 m/s to 0 within 1.25 s asks for -8 m/s^2, beyond the -4.05 m/s^2 bound.
  const ScoringScene scene = StraightRoadScene(10.0);
  const ProposalScore s = ScoreOne(scene, PlanFrom([](double t) {
                                     const double tt = std::min(t, 1.25);
                                     return Pose2{10.0 * tt - 4.0 * tt * tt, 0.0, 0.0};
                                   }));
  EXPECT_EQ(s.comfort, 0.0);
  EXPECT_FALSE(s.comfort_detail.checks[0].passed);
  EXPECT_EQ(s.comfort_detail.checks[0].name, "lon_accel");
  EXPECT_LT(s.comfort_detail.checks[0].min_value, -4.05);
}

TEST(PdmScorer, DrivingInTheOncomingLaneFailsDdcOnly) {
  ScoringScene scene = StraightRoadScene(10.0);
  scene.route.lane_ids = {"road_0"};  // lane 1 is not on the route: treat it as oncoming
  scene.ego.X_W_rear_axle.y = kLane1CenterY;
  const ProposalScore s = ScoreOne(scene, ConstantSpeedPlan(10.0));
  EXPECT_EQ(s.ddc, 0.0);  // 10 m in the last second, over 6 m
  EXPECT_EQ(s.dac, 1.0);
  EXPECT_EQ(s.nc, 1.0);
  // DDC has weight 0 in v1.1.
  EXPECT_EQ(s.pdms, (5.0 * s.ep + 5.0 * s.ttc + 2.0 * s.comfort) / 12.0);
}

TEST(PdmScorer, InvalidPlansScoreZeroWithReason) {
  const ScoringScene scene = StraightRoadScene(10.0);
  const PdmScorer scorer(scene);
  const PdmClosedPlan reference = PlanPdmClosed(scorer);
  std::vector<TrajectoryPoint> pts = ConstantSpeedPlan(10.0).points();
  std::vector<TrajectoryPoint> nan_pts = pts;
  nan_pts[3].y_m = std::numeric_limits<double>::quiet_NaN();
  std::vector<TrajectoryPoint> backwards = pts;
  backwards[4].t_s = backwards[3].t_s;
  const std::vector<Trajectory> plans = {Trajectory(nan_pts), Trajectory({pts[0]}),
                                         Trajectory(backwards)};
  const std::vector<ProposalScore> scores = scorer.ScorePlans(reference.reference, plans);
  const char* expected[] = {"not finite", "needs at least 2", "not after the previous"};
  for (size_t i = 0; i < scores.size(); ++i) {
    EXPECT_FALSE(scores[i].valid);
    EXPECT_EQ(scores[i].pdms, 0.0);
    EXPECT_NE(scores[i].invalid_reason.find(expected[i]), std::string::npos)
        << scores[i].invalid_reason;
  }
}

TEST(PdmScorer, BatchEqualsOneAtATimeBitForBit) {
  ScoringScene scene = StraightRoadScene(8.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 12; ++i) {
    scene.agents.push_back(ConstantVelocityAgent(
        "a" + std::to_string(i), AgentClass::kCar,
        {10.0 + 8.0 * i + 2.0 * u(rng), i % 2 ? kLane1CenterY : kLane0CenterY, 0.05 * u(rng)},
        {5.0 + 3.0 * u(rng), 0.2 * u(rng)}));
  }
  const PdmScorer scorer(scene);
  const PdmClosedPlan reference = PlanPdmClosed(scorer);
  std::vector<Trajectory> plans;
  for (int p = 0; p < 16; ++p) {
    const double v = 4.0 + 8.0 * (u(rng) + 1.0) / 2.0, lat = 2.0 * u(rng), yaw = 0.1 * u(rng);
    plans.push_back(PlanFrom([&](double t) { return Pose2{v * t, lat * t / 4.0, yaw * t / 4.0}; }));
  }
  const std::vector<ProposalScore> batch = scorer.ScorePlans(reference.reference, plans);
  for (size_t p = 0; p < plans.size(); ++p) {
    const ProposalScore one = scorer.ScorePlans(reference.reference, {plans[p]}).at(0);
    const double a[] = {batch[p].nc,      batch[p].dac, batch[p].ddc,  batch[p].ttc,
                        batch[p].comfort, batch[p].ep,  batch[p].pdms, batch[p].progress_m};
    const double b[] = {one.nc,      one.dac, one.ddc,  one.ttc,
                        one.comfort, one.ep,  one.pdms, one.progress_m};
    EXPECT_EQ(std::memcmp(a, b, sizeof(a)), 0) << "plan " << p;
    ASSERT_EQ(batch[p].states.size(), one.states.size());
    EXPECT_EQ(std::memcmp(batch[p].states.data(), one.states.data(),
                          one.states.size() * sizeof(SimState)),
              0);
  }
}

}  // namespace
}  // namespace wrft::scoring

namespace wrft::scoring {
namespace {

// NAVSIM's PDM-Closed sees only the current agents and forecasts them at constant velocity: its
// plan must not depend on what the scene's futures hold.
TEST(PdmClosed, ChoosesTheSamePlanWithTrueFuturesOrOnlyTheCurrentAgents) {
  ScoringScene with_future = StraightRoadScene(10.0);
  AgentTrack lead = ConstantVelocityAgent("lead", AgentClass::kCar, {25.0, kLane0CenterY, 0.0},
                                          {8.0, 0.0});
  // Its true future brakes hard after 1 s (an oracle would slow down for it).
  for (size_t k = 10; k < lead.steps.size(); ++k) {
    lead.steps[k]->X_W_center.x = lead.steps[9]->X_W_center.x + 0.2 * (k - 9);
    lead.steps[k]->velocity_world_mps = {2.0, 0.0};
  }
  with_future.agents.push_back(lead);
  ScoringScene now_only = with_future;
  now_only.agents[0].steps.resize(1);
  const PdmScorer a(with_future), b(now_only);
  const PdmClosedPlan pa = PlanPdmClosed(a), pb = PlanPdmClosed(b);
  EXPECT_EQ(pa.chosen, pb.chosen);
  EXPECT_EQ(pa.chosen_v2, pb.chosen_v2);
  ASSERT_EQ(pa.traj_ego.size(), pb.traj_ego.size());
  for (size_t i = 0; i < pa.traj_ego.size(); ++i) {
    EXPECT_EQ(pa.traj_ego[i].x_m, pb.traj_ego[i].x_m);
    EXPECT_EQ(pa.traj_ego[i].y_m, pb.traj_ego[i].y_m);
    EXPECT_EQ(pa.traj_ego[i].yaw_rad, pb.traj_ego[i].yaw_rad);
  }
  for (size_t i = 0; i < pa.proposals.size(); ++i) EXPECT_EQ(pa.proposals[i].pdms, pb.proposals[i].pdms);
}


// The centerline margin: an offset proposal wins only by more than the margin over the best
// centerline proposal (proposals are path-major, the centerline's five speeds first).
TEST(PdmClosed, ACenterlineMarginKeepsNearTiesOnTheLanesCentre) {
  ScoringScene scene = StraightRoadScene(10.0);
  // A car parked half on the ego's lane, by its right edge: the centerline proposals stop
  // behind it, those 1 m towards the other lane pass it, so NAVSIM's argmax leaves the centre.
  scene.agents.push_back(ConstantVelocityAgent("parked", AgentClass::kCar,
                                               {30.0, kLane0CenterY - 1.25, 0.0}, {0.0, 0.0}));
  const PdmScorer scorer(scene);
  const PdmClosedPlan navsim = PlanPdmClosed(scorer);
  // The same rule for the v1.1 choice (PDMS) and the v2.2 one (EPDMS).
  auto check = [&](const char* which, auto score, int PdmClosedPlan::*chosen) {
    SCOPED_TRACE(which);
    ASSERT_GE(navsim.*chosen, 5) << "the scene must make NAVSIM's PDM-Closed leave the centerline";
    int centre = 0;
    for (int i = 1; i < 5; ++i) {
      if (score(navsim.proposals[i]) > score(navsim.proposals[centre])) centre = i;
    }
    const double gain = score(navsim.proposals[navsim.*chosen]) - score(navsim.proposals[centre]);
    ASSERT_GT(gain, 0.0);
    PdmClosedParams params;
    params.centerline_margin = gain + 1e-6;  // just above the gain: the centre wins
    EXPECT_EQ(PlanPdmClosed(scorer, params).*chosen, centre);
    params.centerline_margin = gain * 0.5;  // below it: NAVSIM's choice stands
    EXPECT_EQ(PlanPdmClosed(scorer, params).*chosen, navsim.*chosen);
    params.centerline_margin = 0.0;
    EXPECT_EQ(PlanPdmClosed(scorer, params).*chosen, navsim.*chosen);
  };
  check("PDMS", [](const ProposalScore& p) { return p.pdms; }, &PdmClosedPlan::chosen);
  check("EPDMS", [](const ProposalScore& p) { return p.v2.epdms; }, &PdmClosedPlan::chosen_v2);
}

// The margin never trades a collision for PDMS: a car stopped 20 m ahead by the lane's right edge,
// too close to stop for, is hit by every centerline proposal and passed by the left offset ones;
// even a margin larger than any PDMS gain keeps the pass.
TEST(PdmClosed, ACenterlineMarginNeverChoosesACollision) {
  ScoringScene scene = StraightRoadScene(10.0);
  scene.agents.push_back(ConstantVelocityAgent("stopped", AgentClass::kCar,
                                               {20.0, kLane0CenterY - 1.5, 0.0}, {0.0, 0.0}));
  const PdmScorer scorer(scene);
  const PdmClosedPlan navsim = PlanPdmClosed(scorer);
  for (int i = 0; i < 5; ++i) ASSERT_EQ(navsim.proposals[i].nc, 0.0) << "centerline proposal " << i;
  ASSERT_GE(navsim.chosen, 5);
  ASSERT_EQ(navsim.proposals[navsim.chosen].nc, 1.0);
  PdmClosedParams params;
  params.centerline_margin = 10.0;
  const PdmClosedPlan plan = PlanPdmClosed(scorer, params);
  EXPECT_EQ(plan.chosen, navsim.chosen);
  EXPECT_EQ(plan.chosen_v2, navsim.chosen_v2);
}

// NAVSIM's EP reference is PDM-Closed's chosen proposal tracked from its own first pose, the
// ego's projection on the proposal's path; a policy's plan is tracked from the ego pose. With
// the ego 0.6 m right of its lane's centre the two differ from the first step on.
TEST(PdmClosed, TheEpReferenceIsTrackedFromTheProposalsFirstPoseOnItsPath) {
  ScoringScene scene = StraightRoadScene(8.0);
  scene.ego.X_W_rear_axle.y -= 0.6;
  const PdmScorer scorer(scene);
  const PdmClosedPlan plan = PlanPdmClosed(scorer);
  ASSERT_TRUE(plan.reference.valid);
  const ProposalScore from_ego = scorer.EvaluatePlan(plan.traj_ego);
  ASSERT_TRUE(from_ego.valid);
  ASSERT_EQ(plan.reference.states.size(), from_ego.states.size());
  // Both start at the ego's state; tracking the on-path first pose steers back sooner.
  double largest_difference_m = 0.0;
  for (size_t k = 1; k < from_ego.states.size(); ++k) {
    largest_difference_m = std::max(
        largest_difference_m, std::abs(plan.reference.states[k].y_m - from_ego.states[k].y_m));
  }
  EXPECT_GT(largest_difference_m, 1e-3);
  EXPECT_GT(plan.reference.states[10].y_m, from_ego.states[10].y_m);  // nearer the centre
}

// An agent whose box already overlaps the ego's at planning time is on NAVSIM's PDM-Closed
// ignore list: it neither zeroes the proposals' NC nor stops them as a lead.
TEST(PdmClosed, AnAgentAlreadyOverlappingTheEgoIsIgnored) {
  ScoringScene scene = StraightRoadScene(5.0);
  // A car standing with its rear 1 m inside the ego's front bumper (4.05 m ahead of the axle).
  scene.agents.push_back(ConstantVelocityAgent("inside", AgentClass::kCar,
                                               {3.05 + 2.25, kLane0CenterY, 0.0}, {0.0, 0.0}));
  const PdmScorer scorer(scene);
  const PdmClosedPlan plan = PlanPdmClosed(scorer);
  for (const ProposalScore& p : plan.proposals) EXPECT_EQ(p.nc, 1.0);
  // Nothing else on the road: the chosen proposal drives on (the lead would have stopped it).
  EXPECT_GT(plan.traj_ego[39].x_m, 15.0);
  // Scored against the scene itself, the ego drives into the car, as NAVSIM's reference would.
  EXPECT_EQ(plan.reference.nc, 0.0);
}

// PDM-Closed scores its proposals against a forecast that runs 1 s past them (NAVSIM's
// observation), so its TTC look-aheads from the last states meet a car that crosses the lane
// ahead only after 4 s: no centerline proposal collides with it within the scored 4 s, and the
// fastest one's TTC fails on it.
TEST(PdmClosed, ItsOwnTtcCheckSeesTheForecastPastFourSeconds) {
  ScoringScene scene = StraightRoadScene(10.0);
  // From 10 m left of the ego's lane centre, crossing at 2.61 m/s: at the lane centre at 4.5 s.
  scene.agents.push_back(ConstantVelocityAgent("crossing", AgentClass::kCar,
                                               {46.0, testing::kLane0CenterY + 11.75, -M_PI / 2},
                                               {0.0, -2.61}));
  const PdmScorer scorer(scene);
  const PdmClosedPlan plan = PlanPdmClosed(scorer);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(plan.proposals[i].nc, 1.0) << "centerline proposal " << i;
  const ProposalScore& fastest = plan.proposals[4];  // the centerline at 1.0 x the limit
  EXPECT_EQ(fastest.ttc, 0.0);
  // Found from a state whose 0.9 s look-ahead lies past the proposal's 4 s (step 40); with a 4 s
  // forecast that look-ahead was skipped and this proposal's TTC was 1 (checked on the old code).
  EXPECT_GT(fastest.ttc_violation_step + 9, 40);
}

TEST(PdmClosed, NoOffsetsOrNoSpeedsIsAClearError) {
  const ScoringScene scene = StraightRoadScene(10.0);  // the scorer keeps a reference to it
  const PdmScorer scorer(scene);
  PdmClosedParams params;
  params.lateral_offsets_m.clear();
  EXPECT_THROW(PlanPdmClosed(scorer, params), std::invalid_argument);
}

}  // namespace
}  // namespace wrft::scoring
