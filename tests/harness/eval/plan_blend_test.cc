// Blending a plan with the previous one (harness/eval/plan_blend.h) on hand-built plans.
#include "harness/eval/plan_blend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "harness/eval/policy.h"

namespace wrft::harness {
namespace {

// 8 poses 0.5 s apart at speed_mps along +x, offset y_m sideways.
Trajectory Straight(double speed_mps, double y_m) {
  std::vector<TrajectoryPoint> pts;
  for (int i = 1; i <= 8; ++i) pts.push_back({0.5 * i, speed_mps * 0.5 * i, y_m, 0.0});
  return Trajectory(std::move(pts));
}

TEST(PlanBlend, TimeModeTakesThePreviousPlansPoseAtTheSameAbsoluteTime) {
  // The previous plan, made 0.5 s ago 5 m behind, went at 10 m/s 1 m to the left; the new plan
  // goes at 10 m/s on the ego's line. At w = 0.5 each point lies halfway, 0.5 m left, except the
  // last, which the previous plan's 4 s horizon does not reach.
  const Trajectory previous = Straight(10.0, 1.0);
  const Trajectory blended =
      BlendWithPreviousPlan(Straight(10.0, 0.0), previous, {0.0, 0.0, 0.0}, {5.0, 0.0, 0.0}, 0.5,
                            {0.5, PlanBlendMode::kTime});
  ASSERT_EQ(blended.size(), 8u);
  for (size_t i = 0; i + 1 < 8; ++i) {
    EXPECT_NEAR(blended[i].x_m, 5.0 * (i + 1), 1e-9) << i;
    EXPECT_NEAR(blended[i].y_m, 0.5, 1e-9) << i;
    EXPECT_NEAR(blended[i].t_s, 0.5 * (i + 1), 1e-12);
  }
  EXPECT_NEAR(blended[7].y_m, 0.0, 1e-12);
  EXPECT_NEAR(blended[7].x_m, 40.0, 1e-12);
}

TEST(PlanBlend, TimeModeDelaysBrakingAndPathModeDoesNot) {
  // The previous plan drove on at 10 m/s; the new one brakes to a stop within 2 m. In time mode
  // the blend carries half the old speed; in path mode every point keeps its distance ahead.
  const Trajectory previous = Straight(10.0, 0.0);
  std::vector<TrajectoryPoint> stop;
  for (int i = 1; i <= 8; ++i) stop.push_back({0.5 * i, std::min(2.0, 0.5 * i), 0.0, 0.0});
  const Trajectory braking(stop);
  const Pose2 then{0.0, 0.0, 0.0}, now{5.0, 0.0, 0.0};
  const Trajectory by_time =
      BlendWithPreviousPlan(braking, previous, then, now, 0.5, {0.5, PlanBlendMode::kTime});
  const Trajectory by_path =
      BlendWithPreviousPlan(braking, previous, then, now, 0.5, {0.5, PlanBlendMode::kPath});
  EXPECT_GT(by_time[3].x_m, 10.0);
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(by_path[i].x_m, braking[i].x_m, 1e-9) << i;
    EXPECT_NEAR(by_path[i].y_m, 0.0, 1e-9) << i;
  }
}

TEST(PlanBlend, PathModeMovesOnlyAcrossThePreviousPath) {
  // The previous plan, made at the same place 0.5 s ago heading +x, kept 1 m left at any speed;
  // the new plan is faster, on the ego's line, and reaches beyond the previous plan's end (the
  // last segment is extended). Each point moves 0.5 m left and stays as far ahead.
  const Trajectory previous = Straight(5.0, 1.0);  // ends at 20 m
  const Trajectory fast = Straight(12.0, 0.0);     // ends at 48 m
  const Trajectory blended = BlendWithPreviousPlan(fast, previous, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0},
                                                   0.5, {0.5, PlanBlendMode::kPath});
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(blended[i].x_m, fast[i].x_m, 1e-9) << i;
    EXPECT_NEAR(blended[i].y_m, 0.5, 1e-9) << i;
    EXPECT_NEAR(blended[i].yaw_rad, 0.0, 1e-12) << i;
  }
}

TEST(PlanBlend, PathModeFollowsTheHeadingOfAReversingPlanNotItsDirectionOfTravel) {
  // A previous plan that creeps backwards, its poses heading +x: the headings blend towards +x,
  // never towards the backward chord (a half turn).
  std::vector<TrajectoryPoint> back;
  for (int i = 1; i <= 8; ++i) back.push_back({0.5 * i, -0.1 * i, 0.0, 0.0});
  std::vector<TrajectoryPoint> ahead;
  for (int i = 1; i <= 8; ++i) ahead.push_back({0.5 * i, 0.5 * i, 0.2, 0.1});
  const Trajectory blended = BlendWithPreviousPlan(Trajectory(ahead), Trajectory(back), {}, {}, 0.5,
                                                   {0.5, PlanBlendMode::kPath});
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(blended[i].yaw_rad, 0.05, 1e-9) << i;
    EXPECT_NEAR(blended[i].y_m, 0.1, 1e-9) << i;
    EXPECT_NEAR(blended[i].x_m, ahead[i].x_m, 1e-9) << i;  // ahead of the path's start: only across
  }
}

TEST(PlanBlend, ANewPlanIsLeftAsItIsWithoutAUsablePreviousPlan) {
  const Trajectory fresh = Straight(10.0, 0.3);
  auto same = [&](const Trajectory& t) {
    ASSERT_EQ(t.size(), fresh.size());
    for (size_t i = 0; i < t.size(); ++i) {
      EXPECT_EQ(t[i].x_m, fresh[i].x_m);
      EXPECT_EQ(t[i].y_m, fresh[i].y_m);
      EXPECT_EQ(t[i].yaw_rad, fresh[i].yaw_rad);
    }
  };
  for (PlanBlendMode mode : {PlanBlendMode::kTime, PlanBlendMode::kPath}) {
    same(BlendWithPreviousPlan(fresh, Trajectory(), {}, {}, 0.5, {0.5, mode}));
    same(BlendWithPreviousPlan(fresh, Straight(10.0, 1.0), {}, {}, 0.5, {0.0, mode}));
    same(BlendWithPreviousPlan(fresh, Straight(10.0, 1.0), {}, {}, 0.0, {0.5, mode}));
    same(BlendWithPreviousPlan(fresh, Straight(10.0, 1.0), {}, {}, 4.5, {0.5, mode}));  // stale
    std::vector<TrajectoryPoint> nan_pts = Straight(10.0, 1.0).points();
    nan_pts[3].y_m = std::numeric_limits<double>::quiet_NaN();
    same(BlendWithPreviousPlan(fresh, Trajectory(nan_pts), {}, {}, 0.5, {0.5, mode}));
  }
  // A standing previous plan has no path to blend towards.
  std::vector<TrajectoryPoint> standing;
  for (int i = 1; i <= 8; ++i) standing.push_back({0.5 * i, 0.0, 0.0, 0.0});
  same(
      BlendWithPreviousPlan(fresh, Trajectory(standing), {}, {}, 0.5, {0.5, PlanBlendMode::kPath}));
}

TEST(PlanBlend, AGatedPathBlendKeepsSmallDisagreementsAndLetsLargeOnesThrough) {
  // The previous plan, made 0.5 s ago 5 m behind, ran 0.3 m left of the ego's line now; the new
  // plan's points lie on that line and then, on purpose, 3 m to the right. With a 1 m gate the
  // near points move 0.5 x exp(-0.09) of 0.3 m, the far ones 0.5 x exp(-10.89) of 3.3 m.
  std::vector<TrajectoryPoint> pts = Straight(10.0, 0.0).points();
  for (size_t i = 4; i < 8; ++i) pts[i].y_m = -3.0;
  const Trajectory blended =
      BlendWithPreviousPlan(Trajectory(pts), Straight(10.0, 0.0), {0.0, 0.3, 0.0}, {5.0, 0.0, 0.0},
                            0.5, {0.5, PlanBlendMode::kPath, 1.0});
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(blended[i].y_m, 0.3 * 0.5 * std::exp(-0.09), 1e-9) << i;
  }
  for (size_t i = 4; i < 8; ++i) {
    EXPECT_NEAR(blended[i].y_m, -3.0 + 3.3 * 0.5 * std::exp(-3.3 * 3.3), 1e-9) << i;
    EXPECT_LT(blended[i].y_m, -2.99) << i;
  }
  EXPECT_EQ(MakePolicy("blended:0.5:path1:constant-velocity")->Name(),
            "blended:0.5:path1:constant-velocity");
  for (const char* bad :
       {"blended:0.5:path0:constant-velocity", "blended:0.5:pathx:constant-velocity",
        "blended:0.5:path-1:constant-velocity"}) {
    EXPECT_THROW(MakePolicy(bad), std::invalid_argument) << bad;
  }
}

TEST(PlanBlend, AGuidePlanPullsThePathAcrossItAndKeepsTheSpeedProfile) {
  // The new plan brakes on the ego's line; the guide (another planner's plan of the same tick)
  // drives on along a line through the ego at slope 0.1. At w = 0.5 each point moves halfway to
  // its foot on the guide's line, across that line only, and turns halfway to the guide's heading
  // there; a
  // point's distance ahead changes by that sideways move alone, so the braking stays.
  std::vector<TrajectoryPoint> stop, guide;
  for (int i = 1; i <= 8; ++i) {
    stop.push_back({0.5 * i, std::min(6.0, 2.0 * i), 0.0, 0.0});
    guide.push_back({0.5 * i, 5.0 * i, 0.5 * i, std::atan(0.1)});
  }
  const Trajectory blended =
      BlendWithGuidePlan(Trajectory(stop), Trajectory(guide), {0.5, PlanBlendMode::kTime});
  ASSERT_EQ(blended.size(), 8u);
  for (size_t i = 0; i < 8; ++i) {
    const double x = stop[i].x_m, foot_x = x / 1.01, foot_y = 0.1 * x / 1.01;
    EXPECT_NEAR(blended[i].x_m, x + 0.5 * (foot_x - x), 1e-9) << i;
    EXPECT_NEAR(blended[i].y_m, 0.5 * foot_y, 1e-9) << i;
    // The guide's heading turns from the ego's (0) to atan(0.1) along its first segment (5 m).
    const double foot_yaw = std::min(1.0, foot_x / 5.0) * std::atan(0.1);
    EXPECT_NEAR(blended[i].yaw_rad, 0.5 * foot_yaw, 1e-9) << i;
    EXPECT_EQ(blended[i].t_s, stop[i].t_s);
  }
  EXPECT_NEAR(blended[7].x_m, blended[3].x_m, 1e-9);  // still standing from 2 s on
  // A guide that stands, is empty or is not finite leaves the plan as it is.
  std::vector<TrajectoryPoint> standing(8, {0.0, 0.0, 0.0, 0.0});
  for (int i = 0; i < 8; ++i) standing[i].t_s = 0.5 * (i + 1);
  std::vector<TrajectoryPoint> nan_guide = guide;
  nan_guide[2].y_m = std::numeric_limits<double>::quiet_NaN();
  for (const Trajectory& g : {Trajectory(standing), Trajectory(), Trajectory(nan_guide)}) {
    const Trajectory same = BlendWithGuidePlan(Trajectory(stop), g, {0.5, PlanBlendMode::kPath});
    for (size_t i = 0; i < 8; ++i) EXPECT_EQ(same[i].y_m, 0.0) << i;
  }
}

TEST(BlendedPolicy, WrapsAPolicyAndStartsAfreshEachEpisode) {
  // constant-velocity plans along the ego's heading; a blended one, after the ego turned by
  // 0.2 rad in 0.5 s, leans its plan towards the previous heading.
  std::unique_ptr<Policy> p = MakePolicy("blended:0.5:time:constant-velocity");
  EXPECT_EQ(p->Name(), "blended:0.5:time:constant-velocity");
  Observation o;
  o.ego.velocity_body_mps = {10.0, 0.0};
  o.time_s = 0.0;
  const Trajectory first = p->Plan(o).traj_ego;
  EXPECT_NEAR(first[2].y_m, 0.0, 1e-12);
  o.time_s = 0.5;
  o.ego.X_W_rear_axle = {5.0, 0.0, 0.2};
  const Trajectory second = p->Plan(o).traj_ego;
  EXPECT_LT(second[2].y_m, -0.05);  // towards the old heading: to the ego's right now
  o.time_s = 0.0;                   // a new episode: no blending
  const Trajectory fresh = p->Plan(o).traj_ego;
  EXPECT_NEAR(fresh[2].y_m, 0.0, 1e-12);
  for (const char* bad : {"blended:x:constant-velocity", "blended:1.5:constant-velocity",
                          "blended:0.5", "blended:0.5:time:nonexistent"}) {
    EXPECT_THROW(MakePolicy(bad), std::invalid_argument) << bad;
  }
}

TEST(BlendedPolicy, TheShippedPoliciesBlendAndShapeAndACheckpointSpecDoesNeither) {
  const std::string shipped = ShippedWorldRftCheckpoint();
  ASSERT_FALSE(shipped.empty()) << "model/weights/ holds the shipped checkpoints";
  const std::unique_ptr<Policy> worldrft = MakePolicy("worldrft");
  EXPECT_EQ(worldrft->Name().rfind(kShippedInference, 0), 0u) << worldrft->Name();
  EXPECT_EQ(worldrft->Name(),
            "leadstop:0.9:below5:tracked:2:across:blended:0.5:path:worldrft:worldrft_tiny_rft.ckpt");
  EXPECT_EQ(worldrft->WeightFiles(), std::vector<std::string>{shipped});
  EXPECT_EQ(MakePolicy("worldrft-il")->Name().rfind(kShippedInference, 0), 0u);
  const std::unique_ptr<Policy> plain = MakePolicy("worldrft:" + shipped);
  EXPECT_EQ(plain->Name(), "worldrft:worldrft_tiny_rft.ckpt");
}

TEST(EnsemblePolicy, PullsAPolicysPathTowardsItsGuidesAndNamesBoth) {
  // constant-velocity guided by a copy of itself shifted 2 m left at 4 s (perturbed:2): at
  // 10 m/s the guide's path is a line at slope 0.05, and each point moves halfway across to it.
  const std::unique_ptr<Policy> p =
      MakePolicy("ensemble:0.5:[perturbed:2:constant-velocity]:constant-velocity");
  EXPECT_EQ(p->Name(), "ensemble:0.5:[perturbed:2:constant-velocity]:constant-velocity");
  EXPECT_FALSE(p->NeedsImages());
  Observation o;
  o.ego.velocity_body_mps = {10.0, 0.0};
  const Trajectory plan = p->Plan(o).traj_ego;
  ASSERT_FALSE(plan.empty());
  for (size_t i = 0; i < plan.size(); ++i) {
    const double x = 10.0 * plan[i].t_s;
    EXPECT_NEAR(plan[i].y_m, 0.5 * 0.05 * x / 1.0025, 1e-9) << i;
  }
  // A guide that agrees changes nothing; a guide in brackets may hold brackets of its own.
  const Trajectory same =
      MakePolicy("ensemble:0.7:[constant-velocity]:constant-velocity")->Plan(o).traj_ego;
  for (size_t i = 0; i < same.size(); ++i) EXPECT_NEAR(same[i].y_m, 0.0, 1e-12) << i;
  const std::unique_ptr<Policy> nested = MakePolicy(
      "ensemble:0.5:[ensemble:1:[perturbed:2:constant-velocity]:constant-velocity]:"
      "constant-velocity");
  EXPECT_NEAR(nested->Plan(o).traj_ego[7].y_m, plan[7].y_m, 1e-9);
  // Gated at 1 m, a point d across from the guide's path moves by 0.5 exp(-d^2) of d.
  const Trajectory gated =
      MakePolicy("ensemble:0.5:gate1:[perturbed:2:constant-velocity]:constant-velocity")
          ->Plan(o)
          .traj_ego;
  for (size_t i = 0; i < gated.size(); ++i) {
    const double d = 0.05 * 10.0 * gated[i].t_s / std::sqrt(1.0025);
    EXPECT_NEAR(gated[i].y_m, 0.5 * std::exp(-d * d) * 0.05 * 10.0 * gated[i].t_s / 1.0025, 1e-9)
        << i;
  }
  for (const char* bad :
       {"ensemble:0.5:constant-velocity", "ensemble:2:[constant-velocity]:constant-velocity",
        "ensemble:x:[constant-velocity]:constant-velocity",
        "ensemble:0.5:[constant-velocity:constant-velocity",
        "ensemble:0.5:[constant-velocity]constant-velocity",
        "ensemble:0.5:[nonexistent]:constant-velocity",
        "ensemble:0.5:gate0:[constant-velocity]:constant-velocity",
        "ensemble:0.5:gatex:[constant-velocity]:constant-velocity", "ensemble:0.5:gate1"}) {
    EXPECT_THROW(MakePolicy(bad), std::invalid_argument) << bad;
  }
}

TEST(EnsemblePolicy, RecordsTheWeightsOfBothCheckpoints) {
  const std::string rft = ShippedWorldRftCheckpoint();
  ASSERT_FALSE(rft.empty()) << "model/weights/ holds the shipped checkpoints";
  const std::string il = (std::filesystem::path(rft).parent_path() / "worldrft_tiny.ckpt").string();
  const std::unique_ptr<Policy> p =
      MakePolicy("ensemble:0.5:[worldrft:" + il + "]:worldrft:" + rft);
  EXPECT_EQ(p->WeightFiles(), (std::vector<std::string>{rft, il}));
  EXPECT_TRUE(p->NeedsImages());
  ASSERT_NE(p->Rig(), nullptr);
}

}  // namespace
}  // namespace wrft::harness
