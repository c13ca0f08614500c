// Plans pre-shaped for the LQR tracker (harness/eval/tracker_inverse.h) on hand-built plans.
#include "harness/eval/tracker_inverse.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/pose2.h"
#include "harness/eval/policy.h"
#include "scoring/trajectory_sim.h"

namespace wrft::harness {
namespace {

// The ego at the origin heading +x at speed_mps (steering straight).
EgoState Ego(double speed_mps) {
  EgoState e;
  e.velocity_body_mps = {speed_mps, 0.0};
  return e;
}

// 8 poses 0.5 s apart at speed_mps on a left arc of radius_m from the origin.
Trajectory LeftArc(double speed_mps, double radius_m) {
  std::vector<TrajectoryPoint> pts;
  for (int i = 1; i <= 8; ++i) {
    const double a = speed_mps * 0.5 * i / radius_m;
    pts.push_back({0.5 * i, radius_m * std::sin(a), radius_m * (1.0 - std::cos(a)), a});
  }
  return Trajectory(std::move(pts));
}

// The tracked motion of `handed` against `plan`'s poses at their times: the largest distance.
double LargestMiss(const EgoState& ego, const Trajectory& plan, const Trajectory& handed) {
  const std::vector<scoring::SimState> s =
      scoring::SimulatePlan(ego, handed, 41, 0.1, scoring::VehicleParams{}, scoring::LqrParams{});
  double worst = 0.0;
  for (const TrajectoryPoint& p : plan.points()) {
    const scoring::SimState& q = s[static_cast<size_t>(std::lround(p.t_s / 0.1))];
    worst = std::max(worst, std::hypot(q.x_m - p.x_m, q.y_m - p.y_m));
  }
  return worst;
}

// How far the tracked motion of `handed` strays from `plan`'s path (the polyline from the ego
// origin through its poses): the largest distance of any of its 41 states from that path.
double LargestDistanceFromPath(const EgoState& ego, const Trajectory& plan,
                               const Trajectory& handed) {
  const std::vector<scoring::SimState> s =
      scoring::SimulatePlan(ego, handed, 41, 0.1, scoring::VehicleParams{}, scoring::LqrParams{});
  std::vector<Point2> path{{0.0, 0.0}};
  for (const TrajectoryPoint& p : plan.points()) path.push_back({p.x_m, p.y_m});
  double worst = 0.0;
  for (const scoring::SimState& q : s) {
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const double ax = path[i].x, ay = path[i].y;
      const double bx = path[i + 1].x - ax, by = path[i + 1].y - ay;
      const double t =
          std::clamp(((q.x_m - ax) * bx + (q.y_m - ay) * by) / (bx * bx + by * by), 0.0, 1.0);
      nearest = std::min(nearest, std::hypot(q.x_m - ax - t * bx, q.y_m - ay - t * by));
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

TEST(TrackerInverse, TheTrackedMotionOfTheShapedPlanMeetsABendThatThePlanItselfMisses) {
  // A 20 m radius bend at 8 m/s from a straight-ahead start: the tracker lags it.
  const EgoState ego = Ego(8.0);
  const Trajectory plan = LeftArc(8.0, 20.0);
  TrackerInverseOptions options;
  options.iterations = 3;
  const TrackerInverseResult r =
      InvertTracker(ego, plan, scoring::VehicleParams{}, scoring::LqrParams{}, options);
  const double before = LargestMiss(ego, plan, plan);
  EXPECT_NEAR(r.max_miss_before_m, before, 1e-9);
  // What it reports is what the tracker makes of the returned plan, and it is closer.
  EXPECT_NEAR(r.max_miss_after_m, LargestMiss(ego, plan, r.plan_ego), 1e-9);
  EXPECT_LT(r.max_miss_after_m, before);
  // The tracked motion keeps to the plan's path (the drivable area's concern) much better; how
  // far behind along it the tracker runs is left alone.
  const double off_path_before = LargestDistanceFromPath(ego, plan, plan);
  const double off_path_after = LargestDistanceFromPath(ego, plan, r.plan_ego);
  EXPECT_GT(off_path_before, 0.2);
  EXPECT_LT(off_path_after, 0.6 * off_path_before) << off_path_before;  // 1.34 -> 0.70 m
}

TEST(TrackerInverse, AcrossOnlyEachPoseMovesAcrossItsPlannedHeadingAndWithinItsCap) {
  const Trajectory plan = LeftArc(8.0, 20.0);
  TrackerInverseOptions options;  // across the plan, heading corrected: the defaults
  const TrackerInverseResult r =
      InvertTracker(Ego(8.0), plan, scoring::VehicleParams{}, scoring::LqrParams{}, options);
  ASSERT_EQ(r.plan_ego.size(), plan.size());
  double moved = 0.0;
  for (size_t j = 0; j < plan.size(); ++j) {
    const double dx = r.plan_ego[j].x_m - plan[j].x_m, dy = r.plan_ego[j].y_m - plan[j].y_m;
    EXPECT_NEAR(dx * std::cos(plan[j].yaw_rad) + dy * std::sin(plan[j].yaw_rad), 0.0, 1e-9) << j;
    EXPECT_LE(std::hypot(dx, dy), options.max_shift_m + 1e-12) << j;
    EXPECT_LE(std::abs(WrapAngle(r.plan_ego[j].yaw_rad - plan[j].yaw_rad)),
              options.max_turn_rad + 1e-12);
    EXPECT_DOUBLE_EQ(r.plan_ego[j].t_s, plan[j].t_s);
    moved = std::max(moved, std::hypot(dx, dy));
  }
  EXPECT_GT(moved, 0.05);  // it did move the bend's poses
}

TEST(TrackerInverse, AStandingPlanAnInvalidOneAndOneOffTheGridAreHandedOnAsTheyAre) {
  const auto same = [](const Trajectory& a, const Trajectory& b) {
    if (a.size() != b.size()) return false;
    for (size_t j = 0; j < a.size(); ++j) {
      if (!(a[j].x_m == b[j].x_m && a[j].y_m == b[j].y_m && a[j].yaw_rad == b[j].yaw_rad &&
            a[j].t_s == b[j].t_s))
        return false;
    }
    return true;
  };
  TrackerInverseOptions options;
  options.iterations = 4;
  // Standing: no arc length, so nothing may move (the tracker cannot steer a car that stays).
  std::vector<TrajectoryPoint> standing;
  for (int i = 1; i <= 8; ++i) standing.push_back({0.5 * i, 0.0, 0.0, 0.0});
  const Trajectory stand(standing);
  EXPECT_TRUE(same(InvertTracker(Ego(0.0), stand, {}, {}, options).plan_ego, stand));
  // Not finite.
  std::vector<TrajectoryPoint> bad = LeftArc(8.0, 20.0).points();
  bad[3].y_m = std::numeric_limits<double>::quiet_NaN();
  const TrackerInverseResult rb = InvertTracker(Ego(8.0), Trajectory(bad), {}, {}, options);
  EXPECT_TRUE(std::isnan(rb.plan_ego[3].y_m));
  // Times off the simulation's 0.1 s grid (0.25 s apart).
  std::vector<TrajectoryPoint> off = LeftArc(8.0, 20.0).points();
  for (size_t j = 0; j < off.size(); ++j) off[j].t_s = 0.25 * (j + 1);
  EXPECT_TRUE(
      same(InvertTracker(Ego(8.0), Trajectory(off), {}, {}, options).plan_ego, Trajectory(off)));
}

TEST(TrackerInverse, AFiveSecondPlanIsShapedWithinTheSimulatedFourSecondsOnly) {
  // PDM-Closed's plans run 5 s: its first 8 poses are shaped as the 4 s plan's, the last two
  // (which the scorer does not read) stay.
  std::vector<TrajectoryPoint> five;
  for (int i = 1; i <= 10; ++i) {
    const double a = 8.0 * 0.5 * i / 20.0;
    five.push_back({0.5 * i, 20.0 * std::sin(a), 20.0 * (1.0 - std::cos(a)), a});
  }
  TrackerInverseOptions options;
  const Trajectory four_s = LeftArc(8.0, 20.0);
  const Trajectory shaped_four = InvertTracker(Ego(8.0), four_s, {}, {}, options).plan_ego;
  const Trajectory shaped_five =
      InvertTracker(Ego(8.0), Trajectory(five), {}, {}, options).plan_ego;
  ASSERT_EQ(shaped_five.size(), 10u);
  for (size_t j = 0; j < 8; ++j) {
    EXPECT_DOUBLE_EQ(shaped_five[j].x_m, shaped_four[j].x_m) << j;
    EXPECT_DOUBLE_EQ(shaped_five[j].y_m, shaped_four[j].y_m) << j;
  }
  EXPECT_NE(shaped_five[7].y_m, five[7].y_m);
  for (size_t j = 8; j < 10; ++j) {
    EXPECT_EQ(shaped_five[j].x_m, five[j].x_m) << j;
    EXPECT_EQ(shaped_five[j].y_m, five[j].y_m) << j;
  }
}

TEST(TrackerInverse, JudgedAcrossOnlyAPlanWhoseLargestMissIsTheLagAlongItIsShapedToo) {
  // Braking at 1 m/s^2 from 8 m/s while drifting 0.3 m/s to the left: the tracker's largest miss
  // is along the plan, and moving the poses across does not shrink it, so judged by the whole
  // miss the plan goes on unshaped; judged across, it is shaped and its across miss shrinks.
  std::vector<TrajectoryPoint> pts;
  for (int i = 1; i <= 8; ++i) {
    const double t = 0.5 * i;
    pts.push_back({t, 8.0 * t - 0.5 * t * t, 0.3 * t, std::atan2(0.3, 8.0 - t)});
  }
  const Trajectory plan(pts);
  TrackerInverseOptions whole;
  const TrackerInverseResult by_whole = InvertTracker(Ego(8.0), plan, {}, {}, whole);
  TrackerInverseOptions across = whole;
  across.judge_across_only = true;
  const TrackerInverseResult by_across = InvertTracker(Ego(8.0), plan, {}, {}, across);
  double moved_whole = 0.0, moved_across = 0.0;
  for (size_t j = 0; j < plan.size(); ++j) {
    moved_whole = std::max(moved_whole, std::abs(by_whole.plan_ego[j].y_m - plan[j].y_m));
    moved_across = std::max(moved_across, std::abs(by_across.plan_ego[j].y_m - plan[j].y_m));
  }
  EXPECT_EQ(moved_whole, 0.0);
  EXPECT_GT(moved_across, 0.01);
  EXPECT_LT(by_across.max_miss_after_m, by_across.max_miss_before_m);
  // (The miss is taken at each pose's time, so on this path, which bends as the plan slows, the
  // largest distance from the path itself hardly moves: 0.69 m before, 0.70 m after.)
}

TEST(TrackerInverse, PolicySpecNamesTheIterationsAndRefusesOthers) {
  EXPECT_EQ(MakePolicy("tracked:2:constant-velocity")->Name(), "tracked:2:constant-velocity");
  EXPECT_EQ(MakePolicy("tracked:3:across:constant-velocity")->Name(),
            "tracked:3:across:constant-velocity");
  for (const char* bad :
       {"tracked:0:constant-velocity", "tracked:11:constant-velocity",
        "tracked:1.5:constant-velocity", "tracked:x:constant-velocity", "tracked:2"}) {
    EXPECT_THROW(MakePolicy(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace wrft::harness
