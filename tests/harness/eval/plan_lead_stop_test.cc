// Plans stopped short of a standing lead (harness/eval/plan_lead_stop.h) on hand-built plans.
#include "harness/eval/plan_lead_stop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace wrft::harness {
namespace {

// 8 poses 0.5 s apart with these x (m), straight along +x.
Trajectory Straight(const std::vector<double>& x_m) {
  std::vector<TrajectoryPoint> pts;
  for (size_t i = 0; i < x_m.size(); ++i) pts.push_back({0.5 * (i + 1), x_m[i], 0.0, 0.0});
  return Trajectory(std::move(pts));
}

const LeadStopOptions kOptions;  // p >= 0.9, standing below 3 m/s, bumper 4.049 m, margin 1 m

TEST(LeadStop, APlanDrivingIntoAStandingLeadStopsWithItsBumperAMetreShort) {
  const Trajectory plan = Straight({5, 10, 15, 20, 25, 30, 35, 40});
  const Trajectory out = StopShortOfStandingLead(plan, 0.95, 20.0, 0.5, kOptions);
  const double stop_m = 20.0 - 4.049 - 1.0;
  ASSERT_EQ(out.size(), plan.size());
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].t_s, plan[i].t_s);  // the times stay
    EXPECT_NEAR(out[i].x_m, std::min(plan[i].x_m, stop_m), 1e-12) << i;
    EXPECT_EQ(out[i].y_m, 0.0);
  }
}

TEST(LeadStop, ItLeavesThePlanWhenTheHeadIsUnsureOrTheLeadMovesOrThePlanStopsShort) {
  const Trajectory plan = Straight({5, 10, 15, 20, 25, 30, 35, 40});
  auto same = [&](const Trajectory& t) {
    for (size_t i = 0; i < t.size(); ++i) {
      if (t[i].x_m != plan[i].x_m || t[i].y_m != plan[i].y_m) return false;
    }
    return true;
  };
  EXPECT_TRUE(same(StopShortOfStandingLead(plan, 0.89, 20.0, 0.0, kOptions)));  // unsure
  EXPECT_TRUE(same(StopShortOfStandingLead(plan, 1.0, 20.0, 3.0, kOptions)));   // moves
  EXPECT_TRUE(same(StopShortOfStandingLead(plan, 1.0, 50.0, 0.0, kOptions)));   // beyond the plan
  EXPECT_TRUE(same(StopShortOfStandingLead(plan, std::numeric_limits<double>::quiet_NaN(), 20.0,
                                           0.0, kOptions)));
  EXPECT_TRUE(same(StopShortOfStandingLead(
      plan, 1.0, std::numeric_limits<double>::infinity(), 0.0, kOptions)));
}

TEST(LeadStop, ALeadCloserThanTheBumperHoldsThePlanAtTheEgo) {
  const Trajectory out =
      StopShortOfStandingLead(Straight({1, 2, 3, 4, 5, 6, 7, 8}), 1.0, 3.0, 0.0, kOptions);
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].x_m, 0.0);
    EXPECT_EQ(out[i].yaw_rad, 0.0);
  }
}

TEST(LeadStop, OnABendThePlanStopsAlongItsOwnPath) {
  // A quarter circle of radius 20 m to the left, 8 poses; the arc length to pose i is
  // 20 * (pi / 2) * (i + 1) / 8 along the chords' polyline (slightly less than the arc).
  std::vector<TrajectoryPoint> pts;
  const double r = 20.0;
  for (int i = 0; i < 8; ++i) {
    const double a = 0.5 * M_PI * (i + 1) / 8.0;
    pts.push_back({0.5 * (i + 1), r * std::sin(a), r * (1.0 - std::cos(a)), a});
  }
  const Trajectory plan(pts);
  const double gap_m = 20.0;
  const Trajectory out = StopShortOfStandingLead(plan, 1.0, gap_m, 0.0, kOptions);
  const double stop_m = gap_m - 4.049 - 1.0;
  // The stopping point lies on the plan's polyline stop_m from the origin; every pose beyond it
  // is moved there.
  double arc = 0.0, px = 0.0, py = 0.0;
  size_t first_moved = out.size();
  double sx = 0.0, sy = 0.0;
  for (size_t i = 0; i < plan.size(); ++i) {
    const double step = std::hypot(plan[i].x_m - px, plan[i].y_m - py);
    if (arc + step > stop_m) {
      const double f = (stop_m - arc) / step;
      sx = px + f * (plan[i].x_m - px);
      sy = py + f * (plan[i].y_m - py);
      first_moved = i;
      break;
    }
    arc += step;
    px = plan[i].x_m;
    py = plan[i].y_m;
  }
  ASSERT_GT(first_moved, 0u);
  ASSERT_LT(first_moved, out.size());
  bool stopped = false;
  for (size_t i = 0; i < out.size(); ++i) {
    if (i < first_moved) {
      EXPECT_EQ(out[i].x_m, plan[i].x_m) << i;  // before the stop: as planned
      continue;
    }
    EXPECT_NEAR(out[i].x_m, sx, 1e-9) << i;
    EXPECT_NEAR(out[i].y_m, sy, 1e-9) << i;
    EXPECT_GT(out[i].yaw_rad, plan[first_moved - 1].yaw_rad);
    EXPECT_LT(out[i].yaw_rad, plan[first_moved].yaw_rad);
    stopped = true;
  }
  EXPECT_TRUE(stopped);
}

}  // namespace
}  // namespace wrft::harness
