// Plans held to forward motion (harness/eval/plan_forward.h) on hand-built plans, and what the
// LQR tracker makes of them.
#include "harness/eval/plan_forward.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "harness/eval/policy.h"
#include "scoring/trajectory_sim.h"
#include "tests/harness/eval/plan_along_x.h"

namespace wrft::harness {
namespace {

using testing::PlanAlongX;

// The smallest x (m) of the tracked motion of `plan` from a standing ego at the origin.
double LeastTrackedX(const Trajectory& plan) {
  EgoState ego;  // origin, heading +x, standing
  const std::vector<scoring::SimState> s =
      scoring::SimulatePlan(ego, plan, 41, 0.1, scoring::VehicleParams{}, scoring::LqrParams{});
  double least = std::numeric_limits<double>::infinity();
  for (const scoring::SimState& q : s) least = std::min(least, q.x_m);
  return least;
}

TEST(PlanForward, APlanThatNeverBacksUpIsHandedOnBitForBit) {
  std::vector<TrajectoryPoint> pts;
  for (int i = 1; i <= 8; ++i) {
    const double a = 0.3 * i;  // a left arc of radius 10 m
    pts.push_back({0.5 * i, 10.0 * std::sin(a), 10.0 * (1.0 - std::cos(a)), a});
  }
  const Trajectory plan(pts);
  const Trajectory held = HoldForward(plan);
  ASSERT_EQ(held.size(), plan.size());
  for (size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(held[i].t_s, plan[i].t_s);
    EXPECT_EQ(held[i].x_m, plan[i].x_m);
    EXPECT_EQ(held[i].y_m, plan[i].y_m);
    EXPECT_EQ(held[i].yaw_rad, plan[i].yaw_rad);
  }
}

TEST(PlanForward, APlanBackingUpFromStandstillStandsAndTheTrackerNoLongerReverses) {
  const Trajectory backing = PlanAlongX({-0.1, -0.4, -0.9, -1.6, -2.5, -3.4, -4.3, -5.2});
  ASSERT_LT(LeastTrackedX(backing), -2.0);  // the tracker drives the raw plan backwards
  const Trajectory held = HoldForward(backing);
  for (size_t i = 0; i < held.size(); ++i) {
    EXPECT_EQ(held[i].t_s, backing[i].t_s);
    EXPECT_EQ(held[i].x_m, 0.0);
    EXPECT_EQ(held[i].y_m, 0.0);
    EXPECT_EQ(held[i].yaw_rad, 0.0);
  }
  EXPECT_GT(LeastTrackedX(held), -0.01);
}

TEST(PlanForward, PosesAheadOfWhereThePlanStandsStayAsPlanned) {
  // Backs up 1 m, then drives on past its start; then one pose falls back behind the last kept.
  const Trajectory plan = PlanAlongX({-0.5, -1.0, -0.5, 0.5, 2.0, 1.5, 3.0, 4.0});
  const Trajectory held = HoldForward(plan);
  const std::vector<double> want = {0.0, 0.0, 0.0, 0.5, 2.0, 2.0, 3.0, 4.0};
  for (size_t i = 0; i < want.size(); ++i) EXPECT_EQ(held[i].x_m, want[i]) << "pose " << i;
}

TEST(PlanForward, BehindIsMeasuredAlongTheKeptPoseHeading) {
  // Kept pose heads +y (a quarter turn); a pose further along +x but behind along +y is held,
  // one ahead along +y is kept though it lies at a smaller x.
  const Trajectory plan(std::vector<TrajectoryPoint>{
      {0.5, 5.0, 0.0, M_PI / 2}, {1.0, 5.5, -0.1, M_PI / 2}, {1.5, 4.9, 1.0, M_PI / 2}});
  const Trajectory held = HoldForward(plan);
  EXPECT_EQ(held[1].x_m, 5.0);
  EXPECT_EQ(held[1].y_m, 0.0);
  EXPECT_EQ(held[1].yaw_rad, M_PI / 2);
  EXPECT_EQ(held[2].x_m, 4.9);
  EXPECT_EQ(held[2].y_m, 1.0);
}

TEST(PlanForward, AnInvalidPlanIsHandedOnAsItIs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Trajectory plan = PlanAlongX({-1.0, nan, -2.0, -3.0, -4.0, -5.0, -6.0, -7.0});
  const Trajectory held = HoldForward(plan);
  EXPECT_EQ(held[0].x_m, -1.0);
  EXPECT_TRUE(std::isnan(held[1].x_m));
}

// A policy whose every plan backs up 0.5 m per pose, straight behind the ego.
class BackingPolicy final : public Policy {
 public:
  std::string Name() const override { return "backing"; }
  PolicyPlan Plan(const Observation&) override {
    return {PlanAlongX({-0.5, -1.0, -1.5, -2.0, -2.5, -3.0, -3.5, -4.0}), {}, {}, {}};
  }
};

TEST(PlanForward, TheForwardPolicyHoldsTheWrappedPolicysPlans) {
  RegisterPolicyFactory("test-backing", [](const std::string&) {
    return std::unique_ptr<Policy>(new BackingPolicy());
  });
  const std::unique_ptr<Policy> raw = MakePolicy("test-backing");
  const std::unique_ptr<Policy> held = MakePolicy("forward:test-backing");
  EXPECT_EQ(held->Name(), "forward:backing");
  const Observation o;
  ASSERT_EQ(raw->Plan(o).traj_ego[7].x_m, -4.0);
  const Trajectory plan = held->Plan(o).traj_ego;
  ASSERT_EQ(plan.size(), 8u);
  for (size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(plan[i].t_s, 0.5 * (i + 1));
    EXPECT_EQ(plan[i].x_m, 0.0);
  }
}

TEST(PlanForward, PolicySpecNamesTheHold) {
  EXPECT_EQ(MakePolicy("forward:constant-velocity")->Name(), "forward:constant-velocity");
  EXPECT_EQ(MakePolicy("tracked:2:across:forward:blended:0.5:path:constant-velocity")->Name(),
            "tracked:2:across:forward:blended:0.5:path:constant-velocity");
}

}  // namespace
}  // namespace wrft::harness
