// Plans kept behind a lead (harness/eval/plan_lead_stop.h) on hand-built plans, and the gap
// track's speed on hand-built gaps.
#include "harness/eval/plan_lead_stop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tests/harness/eval/plan_along_x.h"

namespace wrft::harness {
namespace {

using testing::PlanAlongX;

const LeadStopOptions kOptions;  // p >= 0.9, standing below 3 m/s, bumper 4.049 m, margin 1 m

TEST(LeadStop, APlanDrivingIntoAStandingLeadStopsWithItsBumperAMetreShort) {
  const Trajectory plan = PlanAlongX({5, 10, 15, 20, 25, 30, 35, 40});
  const Trajectory out = KeepBehindLead(plan, 0.95, 20.0, 0.5, kOptions);
  const double stop_m = 20.0 - 4.049 - 1.0;
  ASSERT_EQ(out.size(), plan.size());
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].t_s, plan[i].t_s);  // the times stay
    EXPECT_NEAR(out[i].x_m, std::min(plan[i].x_m, stop_m), 1e-12) << i;
    EXPECT_EQ(out[i].y_m, 0.0);
  }
}

TEST(LeadStop, ItLeavesThePlanWhenTheHeadIsUnsureOrTheLeadMovesOrThePlanStopsShort) {
  const Trajectory plan = PlanAlongX({5, 10, 15, 20, 25, 30, 35, 40});
  auto same = [&](const Trajectory& t) {
    for (size_t i = 0; i < t.size(); ++i) {
      if (t[i].x_m != plan[i].x_m || t[i].y_m != plan[i].y_m) return false;
    }
    return true;
  };
  EXPECT_TRUE(same(KeepBehindLead(plan, 0.89, 20.0, 0.0, kOptions)));  // unsure
  EXPECT_TRUE(same(KeepBehindLead(plan, 1.0, 20.0, 3.0, kOptions)));   // moves
  EXPECT_TRUE(same(KeepBehindLead(plan, 1.0, 50.0, 0.0, kOptions)));   // beyond the plan
  EXPECT_TRUE(
      same(KeepBehindLead(plan, std::numeric_limits<double>::quiet_NaN(), 20.0, 0.0, kOptions)));
  EXPECT_TRUE(
      same(KeepBehindLead(plan, 1.0, std::numeric_limits<double>::infinity(), 0.0, kOptions)));
}

TEST(LeadStop, ALeadCloserThanTheBumperHoldsThePlanAtTheEgo) {
  const Trajectory out =
      KeepBehindLead(PlanAlongX({1, 2, 3, 4, 5, 6, 7, 8}), 1.0, 3.0, 0.0, kOptions);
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
  const Trajectory out = KeepBehindLead(plan, 1.0, gap_m, 0.0, kOptions);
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

TEST(LeadKeep, APlanStaysShortOfWhereAMovingLeadWillBe) {
  LeadStopOptions keep;
  keep.lead_keeps_speed = true;
  keep.standing_below_mps = std::numeric_limits<double>::infinity();
  // 10 m/s behind a lead 10 m ahead driving 5 m/s: pose i at t = 0.5 (i + 1) may be at most
  // 10 + 5 t - 5.049 m along.
  const Trajectory plan = PlanAlongX({5, 10, 15, 20, 25, 30, 35, 40});
  const Trajectory out = KeepBehindLead(plan, 0.95, 10.0, 5.0, keep);
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_NEAR(out[i].x_m, std::min(plan[i].x_m, 10.0 + 5.0 * plan[i].t_s - 5.049), 1e-12) << i;
  }
  // A lead faster than the plan leaves it as it is; leadstop's options ignore a lead this fast.
  const Trajectory fast = KeepBehindLead(plan, 0.95, 10.0, 12.0, keep);
  for (size_t i = 0; i < fast.size(); ++i) EXPECT_EQ(fast[i].x_m, plan[i].x_m);
  const Trajectory stop = KeepBehindLead(plan, 0.95, 10.0, 5.0, kOptions);
  for (size_t i = 0; i < stop.size(); ++i) EXPECT_EQ(stop[i].x_m, plan[i].x_m);
}

TEST(LeadGapTrack, ItReadsTheLeadsSpeedFromTheGapsAndTheEgosSpeed) {
  LeadGapTrack track(3);
  // The ego drives 8 m/s behind a lead that stands: the gap shrinks 4 m per 0.5 s.
  EXPECT_TRUE(std::isnan(track.Add(1.0, 30.0, 8.0)));
  EXPECT_NEAR(track.Add(1.5, 26.0, 8.0), 0.0, 1e-9);
  EXPECT_NEAR(track.Add(2.0, 22.0, 8.0), 0.0, 1e-9);
  // A lead at 6 m/s: the gap shrinks 1 m per 0.5 s (the oldest plan drops out after three).
  LeadGapTrack moving(3);
  moving.Add(0.0, 20.0, 8.0);
  moving.Add(0.5, 19.0, 8.0);
  EXPECT_NEAR(moving.Add(1.0, 18.0, 8.0), 6.0, 1e-9);
  EXPECT_NEAR(moving.Add(1.5, 17.0, 8.0), 6.0, 1e-9);
  // A gap that jumps (another object, 12 m nearer than the ego's travel explains) restarts it.
  EXPECT_TRUE(std::isnan(moving.Add(2.0, 5.0, 8.0)));
  // So does a plan not after the last one (a new episode), and Lose().
  EXPECT_TRUE(std::isnan(moving.Add(0.5, 4.0, 8.0)));
  moving.Lose();
  EXPECT_TRUE(std::isnan(moving.Add(1.0, 4.0, 8.0)));
  // The speed is never below 0: a gap shrinking faster than the ego drives reads as standing.
  LeadGapTrack fast(2);
  fast.Add(0.0, 20.0, 2.0);
  EXPECT_EQ(fast.Add(0.5, 17.0, 2.0), 0.0);
}

// The speed a plan is kept behind, plan by plan: the head's, the lower of the head's and the gap
// track's (a standing car the head calls moving is caught), or the higher (a car counts as standing
// only when both say so). An unsure head or a new episode restarts the track.
TEST(LeadSpeedReader, ItCombinesTheHeadWithItsGapTrackAsAsked) {
  // The ego at 8 m/s behind a standing car (the gap shrinks 4 m per 0.5 s) that the head says
  // moves at 6 m/s.
  LeadSpeedReader head(LeadSpeedCheck::kHeadOnly, 3, 0.9);
  LeadSpeedReader lower(LeadSpeedCheck::kLowerOfBoth, 3, 0.9);
  for (LeadSpeedReader* r : {&head, &lower}) EXPECT_EQ(r->Read(1.0, 0.95, 30.0, 6.0, 8.0), 6.0);
  EXPECT_EQ(head.Read(1.5, 0.95, 26.0, 6.0, 8.0), 6.0);
  EXPECT_NEAR(lower.Read(1.5, 0.95, 26.0, 6.0, 8.0), 0.0, 1e-9);
  // An unsure head: its own speed, and the track starts again (one plan is not a track).
  EXPECT_EQ(lower.Read(2.0, 0.5, 22.0, 6.0, 8.0), 6.0);
  EXPECT_EQ(lower.Read(2.5, 0.95, 18.0, 6.0, 8.0), 6.0);
  EXPECT_NEAR(lower.Read(3.0, 0.95, 14.0, 6.0, 8.0), 0.0, 1e-9);
  // A new episode (time not after the last plan's) starts again too.
  EXPECT_EQ(lower.Read(0.0, 0.95, 10.0, 6.0, 8.0), 6.0);

  // The ego at 8 m/s behind a car at 8 m/s (the gap stays) that the head says stands.
  LeadSpeedReader higher(LeadSpeedCheck::kHigherOfBoth, 3, 0.9);
  EXPECT_EQ(higher.Read(1.0, 0.95, 20.0, 0.5, 8.0), 0.5);
  EXPECT_NEAR(higher.Read(1.5, 0.95, 20.0, 0.5, 8.0), 8.0, 1e-9);
  EXPECT_NEAR(higher.Read(2.0, 0.95, 20.0, 0.5, 8.0), 8.0, 1e-9);
  // Both saying it stands: it stands.
  LeadSpeedReader both(LeadSpeedCheck::kHigherOfBoth, 3, 0.9);
  both.Read(1.0, 0.95, 30.0, 0.5, 8.0);
  EXPECT_EQ(both.Read(1.5, 0.95, 26.0, 0.5, 8.0), 0.5);
}

}  // namespace
}  // namespace wrft::harness
