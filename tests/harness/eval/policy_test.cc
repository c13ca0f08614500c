// The privileged teachers as policies: NAVSIM's PDM-Closed and the one that keeps to the centre.
#include "harness/eval/policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "scoring/pdm_closed.h"
#include "tests/scoring/scene_builder.h"

namespace wrft::harness {
namespace {

using scoring::testing::ConstantVelocityAgent;
using scoring::testing::kLane0CenterY;
using scoring::testing::StraightRoadScene;

// A slower car (8 m/s against the ego's 10) half on the ego's lane by its right edge, 30 m ahead:
// NAVSIM's argmax passes it 1 m to the left for a little more progress; the centerline teacher
// follows it on the centre, since that gain is under its margin.
TEST(PdmClosedPolicy, TheCenterlineTeacherIsPrivilegedAndLeavesTheCentreOnlyForAClearGain) {
  scoring::ScoringScene scene = StraightRoadScene(10.0);
  scene.agents.push_back(ConstantVelocityAgent("slower", AgentClass::kCar,
                                               {30.0, kLane0CenterY - 1.25, 0.0}, {8.0, 0.0}));
  Observation o;
  o.scene = &scene;
  const auto navsim = MakePolicy("pdm-closed");
  const auto centre = MakePolicy("pdm-closed-centerline");
  EXPECT_EQ(centre->Name(), "pdm-closed-centerline");
  EXPECT_TRUE(centre->Privileged());
  EXPECT_FALSE(centre->NeedsImages());
  const Trajectory a = navsim->Plan(o).traj_ego, b = centre->Plan(o).traj_ego;
  // NAVSIM's plan ends about 1 m left (the offset path); the scene was built so that it does.
  ASSERT_GT(a.points().back().y_m, 0.5);
  // The margin's choice, made by hand from the proposals' scores.
  const scoring::PdmScorer scorer(scene);
  scoring::PdmClosedParams margin;
  margin.centerline_margin = 0.1;
  const scoring::PdmClosedPlan by_hand = scoring::PlanPdmClosed(scorer, margin);
  EXPECT_NEAR(b.points().back().y_m, 0.0, 0.05);  // on the centre
  EXPECT_LT(by_hand.chosen, 5);                   // a centerline proposal
  EXPECT_EQ(b.points().back().y_m, by_hand.traj_ego.points().back().y_m);
  EXPECT_EQ(b.points().back().x_m, by_hand.traj_ego.points().back().x_m);

  // Parked (0 m/s) instead: the centre stops behind it and the pass is worth more than the
  // margin, so the centerline teacher passes it too.
  scene.agents.back() = ConstantVelocityAgent("parked", AgentClass::kCar,
                                              {30.0, kLane0CenterY - 1.25, 0.0}, {0.0, 0.0});
  EXPECT_GT(centre->Plan(o).traj_ego.points().back().y_m, 0.5);
}

// The lead wrappers' names: a tracked:<policy> inside leadkeep: is the wrapped policy, not a track
// length; a policy without a lead head is refused at its first plan, naming what it needs.
TEST(LeadPolicies, TheirSpecsParseAndAPolicyWithoutALeadHeadIsRefused) {
  for (const std::string spec :
       {"leadkeep:0.9:tracked:2:pdm-closed", "leadkeep:0.9:track3:pdm-closed",
        "leadstop:0.5:tracked:2:across:pdm-closed", "leadstop:0.9:below5:pdm-closed",
        "leadstop:0.9:below5:confirm3:pdm-closed", "leadstop:0.9:track4:tracked:2:pdm-closed"}) {
    const auto policy = MakePolicy(spec);
    EXPECT_EQ(policy->Name(), spec);
    EXPECT_TRUE(policy->Privileged());  // what the wrapped one needs
    scoring::ScoringScene scene = StraightRoadScene(10.0);
    Observation o;
    o.scene = &scene;
    try {
      policy->Plan(o);
      ADD_FAILURE() << spec << " planned without a lead";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("lead_head: true"), std::string::npos) << e.what();
    }
  }
  for (const std::string bad :
       {"leadkeep:0.9:track1:pdm-closed", "leadkeep:0.9:track11:pdm-closed",
        "leadstop:1.5:pdm-closed", "leadkeep:pdm-closed", "leadstop:0.9:below0:pdm-closed",
        "leadstop:0.9:below5", "leadstop:0.9:confirm1:pdm-closed",
        "leadkeep:0.9:confirm3:pdm-closed", "leadstop:0.9:below5:confirm11:pdm-closed"}) {
    EXPECT_THROW(MakePolicy(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace wrft::harness
