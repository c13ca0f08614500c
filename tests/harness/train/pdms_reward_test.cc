// harness/train/pdms_reward: each sample of a group is scored as the closed loop scores a
// window's plan (NAVSIM v1.1's PDMS), on a hand-built straight road with a car standing ahead.
#include "harness/train/pdms_reward.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "harness/eval/tracker_inverse.h"
#include "harness/train/collision_reward.h"
#include "scoring/pdm_closed.h"
#include "tests/scoring/scene_builder.h"

namespace wrft::train {
namespace {

using scoring::testing::ConstantVelocityAgent;
using scoring::testing::kLane0CenterY;
using scoring::testing::StraightRoadScene;

// Sample xy of T points at 0.5 s from a function of time giving the ego-frame (x, y).
template <typename F>
void Append(std::vector<float>* xy, int T, F&& at) {
  for (int j = 0; j < T; ++j) {
    const auto [x, y] = at(0.5 * (j + 1));
    xy->insert(xy->end(), {static_cast<float>(x), static_cast<float>(y)});
  }
}

// PDM-Closed's evaluated plan of the scene, as the closed loop's window scoring makes it (the
// episode hands it to observers as TickView::reference).
scoring::ProposalScore WindowReference(const scoring::ScoringScene& scene) {
  const scoring::PdmScorer scorer(scene);
  return scoring::PlanPdmClosed(scorer).reference;
}

TEST(PdmsReward, ASampleIntoAStandingCarOrOffTheRoadScoresZeroOneStoppingShortScoresAsTheWindow) {
  // The ego at 8 m/s in lane 0 (the ego frame is the world's here); a car stands 30 m ahead.
  scoring::ScoringScene scene = StraightRoadScene(8.0);
  scene.agents.push_back(
      ConstantVelocityAgent("standing", AgentClass::kCar, {30.0, kLane0CenterY, 0.0}, {0.0, 0.0}));
  const int T = 8, G = 3;
  std::vector<float> xy;
  Append(&xy, T, [](double t) { return std::pair{8.0 * t, 0.0}; });  // 0: on at 8 m/s, into it
  // 1: brakes at 2 m/s^2 and stands 16 m on, 8.9 m short of the car's rear (its front bumper
  // 4.05 m ahead of the axle).
  Append(&xy, T, [](double t) {
    const double tt = std::min(t, 4.0);
    return std::pair{8.0 * tt - tt * tt, 0.0};
  });
  // 2: brakes alike but drifts right, 1 m per second: off the road's right edge (y = -1.75 from
  // the lane centre) within the horizon.
  Append(&xy, T, [](double t) {
    const double tt = std::min(t, 4.0);
    return std::pair{8.0 * tt - tt * tt, -1.0 * t};
  });
  const std::vector<double> pdms = SamplePdms(xy.data(), G, T, 0.5, scene, WindowReference(scene));
  ASSERT_EQ(pdms.size(), 3u);
  EXPECT_EQ(pdms[0], 0.0);  // an at-fault collision with a standing car: NC 0
  EXPECT_EQ(pdms[2], 0.0);  // DAC 0
  EXPECT_GT(pdms[1], 0.3);
  // The same sample scored as `wrft score` scores a plan (PDM-Closed's reference, then the plan;
  // that scorer also computes EPDMS's columns, which must not move PDMS).
  const scoring::ProposalScore as_window =
      scoring::testing::ScoreOne(scene, SampleAsPlan(&xy[2 * T], T, 0.5));
  EXPECT_EQ(as_window.nc, 1.0);
  EXPECT_EQ(as_window.dac, 1.0);
  EXPECT_DOUBLE_EQ(pdms[1], as_window.pdms);
  EXPECT_EQ(scoring::testing::ScoreOne(scene, SampleAsPlan(xy.data(), T, 0.5)).nc, 0.0);
  EXPECT_EQ(scoring::testing::ScoreOne(scene, SampleAsPlan(&xy[4 * T], T, 0.5)).dac, 0.0);

  // The rewards: weight x PDMS on each sample's last point only.
  std::vector<float> rewards(G * T, 0.0f);
  rewards[3] = -1.0f;  // a per-point term already there is kept
  AddPdmsRewards(pdms, T, 2.0, rewards.data());
  for (int g = 0; g < G; ++g) {
    for (int j = 0; j < T; ++j) {
      const float want =
          j == T - 1 ? static_cast<float>(2.0 * pdms[g]) : (g == 0 && j == 3 ? -1.0f : 0.0f);
      EXPECT_FLOAT_EQ(rewards[g * T + j], want) << g << " " << j;
    }
  }
}

TEST(PdmsReward, WithPlanShapeEachSampleIsScoredAsTheTrackerShapingHandsItOn) {
  // The ego at 8 m/s in lane 0; a sample bending left at that speed on a 150 m radius (3.4 m
  // left at 4 s), which the tracker from straight ahead lags.
  const scoring::ScoringScene scene = StraightRoadScene(8.0);
  const int T = 8;
  std::vector<float> xy;
  Append(&xy, T, [](double t) {
    const double a = 8.0 * t / 150.0;
    return std::pair{150.0 * std::sin(a), 150.0 * (1.0 - std::cos(a))};
  });
  const scoring::ProposalScore reference = WindowReference(scene);
  const double plain = SamplePdms(xy.data(), 1, T, 0.5, scene, reference)[0];
  const double shaped = SamplePdms(xy.data(), 1, T, 0.5, scene, reference, {}, 2)[0];
  const Trajectory sample = SampleAsPlan(xy.data(), T, 0.5);
  harness::TrackerInverseOptions two;
  two.iterations = 2;
  const Trajectory handed =
      harness::InvertTracker(scene.ego, sample, scoring::VehicleParams{}, scoring::LqrParams{}, two)
          .plan_ego;
  double moved_m = 0.0;
  for (size_t j = 0; j < sample.size(); ++j)
    moved_m = std::max(moved_m, std::abs(handed[j].y_m - sample[j].y_m));
  EXPECT_GT(moved_m, 0.01);  // the shaping moved the sample
  EXPECT_DOUBLE_EQ(shaped, scoring::testing::ScoreOne(scene, handed).pdms);
  EXPECT_DOUBLE_EQ(plain, scoring::testing::ScoreOne(scene, sample).pdms);
}

TEST(PdmsReward, AnInvalidSampleScoresZero) {
  const scoring::ScoringScene scene = StraightRoadScene(8.0);
  std::vector<float> xy(2 * 8, 0.0f);
  xy[6] = std::numeric_limits<float>::quiet_NaN();
  const std::vector<double> pdms = SamplePdms(xy.data(), 1, 8, 0.5, scene, WindowReference(scene));
  ASSERT_EQ(pdms.size(), 1u);
  EXPECT_EQ(pdms[0], 0.0);
}

}  // namespace
}  // namespace wrft::train
