// Golden PDMS cases on scenes built here; each asserts the exact sub-scores NAVSIM's rules give.
#include "scoring/pdm_scorer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <random>

#include "scoring/map_polygons.h"
#include "scoring/pdm_closed.h"
#include "tests/scoring/scene_builder.h"

namespace wrft::scoring {
namespace {

using testing::ConstantSpeedPlan;
using testing::ConstantVelocityAgent;
using testing::kLane0CenterY;
using testing::kLane1CenterY;
using testing::PlanFrom;
using testing::RoadSpec;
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
  AgentTrack lead =
      ConstantVelocityAgent("lead", AgentClass::kCar, {25.0, kLane0CenterY, 0.0}, {8.0, 0.0});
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
  for (size_t i = 0; i < pa.proposals.size(); ++i)
    EXPECT_EQ(pa.proposals[i].pdms, pb.proposals[i].pdms);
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
  check(
      "PDMS", [](const ProposalScore& p) { return p.pdms; }, &PdmClosedPlan::chosen);
  check(
      "EPDMS", [](const ProposalScore& p) { return p.v2.epdms; }, &PdmClosedPlan::chosen_v2);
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

// NAVSIM's IDM rollout for one proposal on a straight path along +x, written out from
// navsim/planning/simulation/planner/pdm_planner (batch_idm_policy.py, pdm_generator.py): the
// lead entry starts zeroed and is renewed every second step t from `lead_at(t, s_prev)`, the
// distance from the ego's box to the lead's and the lead's speed along the ego's heading, or
// nothing for the free road (the path's end, less half the ego's length); the gap is the entry's
// progress less the ego's, so it shrinks between renewals; the speed has no floor.
struct LeadSeen {
  double distance_m, speed_mps;
};
template <typename LeadAt>
std::vector<double> NavsimIdmProgress(double s0_m, double v0_mps, double v_target_mps,
                                      double path_length_m, LeadAt&& lead_at) {
  const IdmParams p;
  const VehicleParams veh;
  double lead_progress = 0.0, lead_speed = 0.0, lead_rear = 0.0;
  std::vector<double> s{s0_m};
  double v = v0_mps;
  for (int t = 1; t <= 50; ++t) {
    if (t % 2 == 0) {
      const std::optional<LeadSeen> lead = lead_at(t, s.back());
      lead_speed = 0.0;
      lead_rear = 0.0;
      if (lead) {
        lead_progress = s.back() + lead->distance_m;
        lead_speed = lead->speed_mps;
      } else {
        lead_progress = path_length_m;
        lead_rear = 0.5 * veh.LengthM();
      }
    }
    const double s_star =
        p.min_gap_m + v * p.headway_s +
        v * (v - lead_speed) / (2.0 * std::sqrt(p.accel_max_mps2 * p.decel_max_mps2));
    const double s_alpha = std::max(lead_progress - s.back() - lead_rear, p.min_gap_m);
    double a = p.accel_max_mps2 * (1.0 - std::pow(v / v_target_mps, p.exponent) -
                                   (s_star / s_alpha) * (s_star / s_alpha));
    a = std::clamp(a, -p.decel_max_mps2, p.accel_max_mps2);
    s.push_back(s.back() + v * 0.1);
    v += a * 0.1;
  }
  return s;
}

// A car standing ahead: each centerline proposal's progress is NAVSIM's recurrence to 1e-9 m (the
// gap between the boxes, shrinking between lead updates).
TEST(PdmClosed, ItsIdmFollowsNavsimsRolloutBehindAStandingCar) {
  ScoringScene scene = StraightRoadScene(3.0);
  // Its rear 6 m ahead of the ego's front bumper (4.049 m ahead of the rear axle at x = 0).
  scene.agents.push_back(ConstantVelocityAgent(
      "standing", AgentClass::kCar, {4.049 + 6.0 + 2.25, kLane0CenterY, 0.0}, {0.0, 0.0}));
  const PdmScorer scorer(scene);
  const PdmClosedPlan plan = PlanPdmClosed(scorer);
  ASSERT_EQ(plan.progress_m.size(), 15u);
  const double s0 = plan.progress_m[0][0];
  EXPECT_NEAR(s0, 50.0, 1e-12);  // the lane starts at x = -50
  for (int k = 0; k < 5; ++k) {
    const std::vector<double> expected =
        NavsimIdmProgress(s0, 3.0, 0.2 * (k + 1) * 10.0, 350.0, [&](int, double s_prev) {
          return std::optional<LeadSeen>({std::max(0.0, 6.0 - (s_prev - s0)), 0.0});
        });
    for (int t = 0; t <= 50; ++t) {
      EXPECT_NEAR(plan.progress_m[k][t], expected[t], 1e-9) << "speed " << k << " step " << t;
    }
  }
}

// A car coming towards the ego in its lane is a lead with a negative speed: braking for it at the
// limit from a crawl, NAVSIM's unfloored speed turns negative and the proposal rolls back.
TEST(PdmClosed, ItsIdmSpeedIsNotFlooredAtZero) {
  ScoringScene scene = StraightRoadScene(0.5);
  // Facing the ego, its front 15 m ahead of the ego's front bumper, coming at 4 m/s.
  const double x0 = 4.049 + 15.0 + 2.25;
  scene.agents.push_back(
      ConstantVelocityAgent("oncoming", AgentClass::kCar, {x0, kLane0CenterY, M_PI}, {-4.0, 0.0}));
  const PdmScorer scorer(scene);
  const PdmClosedPlan plan = PlanPdmClosed(scorer);
  const double s0 = plan.progress_m[0][0];
  const std::vector<double> expected =
      NavsimIdmProgress(s0, 0.5, 2.0, 350.0, [&](int t, double s_prev) {
        const double gap = x0 - 2.25 - 4.0 * 0.1 * t - (s_prev - s0 + 4.049);
        return std::optional<LeadSeen>({std::max(0.0, gap), -4.0});
      });
  bool rolled_back = false;
  // Until the car reaches the ego (at step 30 the boxes touch): the slowest proposal stops and
  // rolls back by a fraction of a millimetre at step 29.
  for (int t = 0; t <= 29; ++t) {
    EXPECT_NEAR(plan.progress_m[0][t], expected[t], 1e-9) << "step " << t;
    if (t > 0) rolled_back |= plan.progress_m[0][t] < plan.progress_m[0][t - 1];
  }
  EXPECT_TRUE(rolled_back);
}

// With nothing ahead the lead is the path's end, less half the ego's length (NAVSIM's entry).
TEST(PdmClosed, OnAFreeRoadItsIdmStopsHalfAnEgoBeforeThePathsEnd) {
  RoadSpec road;
  road.x_end_m = 20.0;
  const ScoringScene scene = StraightRoadScene(8.0, road);
  const PdmScorer scorer(scene);
  const PdmClosedPlan plan = PlanPdmClosed(scorer);
  for (int k = 0; k < 5; ++k) {
    const std::vector<double> expected =
        NavsimIdmProgress(50.0, 8.0, 0.2 * (k + 1) * 10.0, 70.0,
                          [](int, double) { return std::optional<LeadSeen>(); });
    for (int t = 0; t <= 50; ++t) {
      EXPECT_NEAR(plan.progress_m[k][t], expected[t], 1e-9) << "speed " << k << " step " << t;
    }
  }
}

// NAVSIM looks for leads only in the corridor the fastest proposal covers in 5 s from the ego's
// progress now: a car standing beyond it is no lead at all, not even once the ego nears it.
TEST(PdmClosed, ACarStandingBeyondTheCorridorIsNoLead) {
  const ScoringScene empty = StraightRoadScene(10.0);
  ScoringScene far = empty;
  // The corridor ends 10 m/s x 5 s = 50 m past the rear axle (51.15 m with its round end); this
  // car's rear is at 52 m.
  far.agents.push_back(
      ConstantVelocityAgent("far", AgentClass::kCar, {54.25, kLane0CenterY, 0.0}, {0.0, 0.0}));
  const PdmScorer a(empty), b(far);
  const PdmClosedPlan pa = PlanPdmClosed(a), pb = PlanPdmClosed(b);
  for (size_t k = 0; k < pa.progress_m.size(); ++k) {
    for (size_t t = 0; t < pa.progress_m[k].size(); ++t) {
      EXPECT_EQ(pa.progress_m[k][t], pb.progress_m[k][t]) << "proposal " << k << " step " << t;
    }
  }
  // Within the corridor the same car is a lead.
  ScoringScene near = empty;
  near.agents.push_back(
      ConstantVelocityAgent("near", AgentClass::kCar, {45.0, kLane0CenterY, 0.0}, {0.0, 0.0}));
  const PdmScorer c(near);
  EXPECT_LT(PlanPdmClosed(c).progress_m[4][40], pa.progress_m[4][40] - 1.0);
}

// NAVSIM's corridor is its path's states within reach (Path::Substring); its paths are drawn
// every few centimetres, so the corridor ends within a point of the 5 s reach. PDM-Closed draws
// a lane given with few points as densely first: on a lane with points at x = 20 and 30 only
// between the ego and the corridor's end (x = 50), a car standing at x = 45 is still a lead (the
// states at 20 and 30 alone would have ended the corridor at x = 30), one past x = 51.15 is not.
TEST(PdmClosed, OnALaneDrawnWithFewPointsTheCorridorStillReachesFiveSeconds) {
  ScoringScene empty = StraightRoadScene(10.0);
  Lane& lane = empty.map.lanes[0];
  lane.centerline = {
      {-50.0, kLane0CenterY}, {20.0, kLane0CenterY}, {30.0, kLane0CenterY}, {300.0, kLane0CenterY}};
  empty.map.IndexLanes();
  auto with_car_at = [&](double x) {
    ScoringScene scene = empty;
    scene.agents.push_back(
        ConstantVelocityAgent("standing", AgentClass::kCar, {x, kLane0CenterY, 0.0}, {0.0, 0.0}));
    return scene;
  };
  const ScoringScene within = with_car_at(45.0), beyond = with_car_at(54.25);
  const PdmScorer a(empty), b(within), c(beyond);
  const PdmClosedPlan pa = PlanPdmClosed(a), pb = PlanPdmClosed(b), pc = PlanPdmClosed(c);
  EXPECT_LT(pb.progress_m[4][40], pa.progress_m[4][40] - 5.0);
  for (size_t t = 0; t < pa.progress_m[4].size(); ++t) {
    EXPECT_EQ(pc.progress_m[4][t], pa.progress_m[4][t]) << "step " << t;
  }
}

// NAVSIM forecasts an agent along its heading at its speed (turned round when it moves
// backwards), not along its velocity vector: a pedestrian beside the road facing across it,
// whose velocity points mostly along the road, walks into the ego's lane in PDM-Closed's eyes.
TEST(PdmClosed, ItForecastsAnAgentAlongItsHeading) {
  const ScoringScene empty = StraightRoadScene(10.0);
  auto with_walker = [&](double yaw_rad) {
    ScoringScene scene = empty;
    scene.agents.push_back(ConstantVelocityAgent("walker", AgentClass::kPedestrian,
                                                 {30.0, -7.0, yaw_rad}, {-2.0, 0.2}, 0.6, 0.6));
    return scene;
  };
  const ScoringScene across = with_walker(M_PI / 2), along = with_walker(std::atan2(0.2, -2.0));
  const PdmScorer a(empty), b(across), c(along);
  const PdmClosedPlan pa = PlanPdmClosed(a), pb = PlanPdmClosed(b), pc = PlanPdmClosed(c);
  // Facing across the road: it crosses lane 0 within 3 s at 2.01 m/s, so the fastest centerline
  // proposal brakes for it.
  EXPECT_LT(pb.progress_m[4][40], pa.progress_m[4][40] - 1.0);
  // Facing where it moves: it stays beside the road (0.2 m/s towards it), no lead.
  for (size_t t = 0; t < pa.progress_m[4].size(); ++t) {
    EXPECT_EQ(pc.progress_m[4][t], pa.progress_m[4][t]) << "step " << t;
  }
}

// A straight road with a connector in the middle: lane "in" to x = 20, connector ":j_0" to x =
// 30, lane "out" on; all on the route, the connector behind a red light.
ScoringScene RedConnectorScene(double ego_x_m) {
  ScoringScene scene;
  scene.token = "red_connector";
  auto add = [&](const std::string& id, const std::string& seg, double x0, double x1,
                 bool connector) {
    Lane lane;
    lane.id = id;
    lane.road_segment_id = seg;
    lane.is_connector = connector;
    lane.centerline = {{x0, kLane0CenterY}, {x1, kLane0CenterY}};
    lane.width_m = 3.5;
    lane.speed_limit_mps = 10.0;
    scene.map.lanes.push_back(lane);
    scene.map.road_segments.push_back({seg, {id}, {}});
    scene.route.edge_ids.push_back(seg);
    scene.route.lane_ids.push_back(id);
  };
  add("in_0", "in", -50.0, 20.0, false);
  add(":j_0", ":j", 20.0, 30.0, true);
  add("out_0", "out", 30.0, 300.0, false);
  scene.map.lanes[0].successor_ids = {":j_0"};
  scene.map.lanes[1].predecessor_ids = {"in_0"};
  scene.map.lanes[1].successor_ids = {"out_0"};
  scene.map.lanes[2].predecessor_ids = {":j_0"};
  CompleteMapPolygons(scene.map, "test scene");
  scene.map.IndexLanes();
  scene.red_light_lane_ids = {":j_0"};
  scene.ego.X_W_rear_axle = {ego_x_m, kLane0CenterY, 0.0};
  scene.ego.velocity_body_mps = {2.0, 0.0};
  return scene;
}

// NAVSIM's PDM-Closed ignores a red light only when the ego's box lies wholly inside the
// light's polygon; with its rear still outside, the light is a lead at distance 0 (its centroid
// is ahead) and every proposal stops.
TEST(PdmClosed, ARedLightIsIgnoredOnlyWhenTheEgoIsWhollyInsideItsPolygon) {
  // Rear axle 0.5 m past the stop line, rear bumper 0.63 m before it.
  const ScoringScene straddling = RedConnectorScene(20.5);
  // Rear bumper 0.37 m past the stop line, front bumper 4.45 m before the connector's end.
  const ScoringScene inside = RedConnectorScene(21.5);
  const PdmScorer a(straddling), b(inside);
  const PdmClosedPlan pa = PlanPdmClosed(a), pb = PlanPdmClosed(b);
  for (int k = 0; k < 5; ++k) {
    EXPECT_LT(pa.progress_m[k][40] - pa.progress_m[k][0], 1.5) << "speed " << k;
  }
  EXPECT_GT(pb.progress_m[4][40] - pb.progress_m[4][0], 15.0);
  // Before the stop line the light is a lead at the distance from the ego's front bumper to its
  // polygon: the fastest proposal stops short of x = 20 (rear axle short of 15.95 m).
  const ScoringScene before = RedConnectorScene(5.0);
  const PdmScorer c(before);
  const PdmClosedPlan pc = PlanPdmClosed(c);
  const double x_final = pc.progress_m[4][50] - pc.progress_m[4][0] + 5.0;
  EXPECT_LT(x_final, 20.0 - 4.049);
  EXPECT_GT(x_final, 20.0 - 4.049 - 3.0);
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
