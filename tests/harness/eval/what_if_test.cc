// What-ifs at a planning window (harness/eval/what_if.h): a forked plan scores exactly what the
// episode records when that plan is given, and forking changes nothing in the episode.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "harness/eval/episode.h"
#include "harness/eval/what_if.h"
#include "scenarios/scenario_loader.h"

namespace wrft::harness {
namespace {

// The inner policy's plan with alternatives: slower (half the distance) and shifted 1.5 m left.
std::vector<Trajectory> Alternatives(const Trajectory& plan) {
  std::vector<TrajectoryPoint> slow, left;
  for (const TrajectoryPoint& p : plan.points()) {
    slow.push_back({p.t_s, 0.5 * p.x_m, 0.5 * p.y_m, p.yaw_rad});
    left.push_back({p.t_s, p.x_m, p.y_m + 1.5 * p.t_s / plan.points().back().t_s, p.yaw_rad});
  }
  return {plan, Trajectory(slow), Trajectory(left)};
}

// Plans as `inner` does and, when forking, asks for the what-ifs of its plan and two others.
class ForkingPolicy final : public Policy {
 public:
  ForkingPolicy(bool fork) : inner_(MakePolicy("constant-velocity")), fork_(fork) {}
  std::string Name() const override { return "forking-constant-velocity"; }
  PolicyPlan Plan(const Observation& o) override {
    PolicyPlan plan = inner_->Plan(o);
    if (fork_) {
      EXPECT_NE(o.forker, nullptr);
      what_ifs.push_back(o.forker->Fork(Alternatives(plan.traj_ego)));
    }
    return plan;
  }
  std::vector<std::vector<WhatIf>> what_ifs;  // [window][plan]

 private:
  std::unique_ptr<Policy> inner_;
  bool fork_;
};

bool SameFutures(const std::vector<scoring::AgentTrack>& a, const std::vector<scoring::AgentTrack>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].id != b[i].id || a[i].steps.size() != b[i].steps.size()) return false;
    for (size_t k = 0; k < a[i].steps.size(); ++k) {
      if (a[i].steps[k].has_value() != b[i].steps[k].has_value()) return false;
      if (!a[i].steps[k]) continue;
      const auto &p = *a[i].steps[k], &q = *b[i].steps[k];
      if (p.X_W_center.x != q.X_W_center.x || p.X_W_center.y != q.X_W_center.y ||
          p.X_W_center.yaw_rad != q.X_W_center.yaw_rad)
        return false;
    }
  }
  return true;
}

void ExpectForkedScoreIsTheWindowsScore(scenarios::EvalMode mode) {
  scenarios::ScenarioSpec s = scenarios::LoadSuite("smoke").scenarios.at(3);  // cut-in
  s.mode = mode;
  s.duration_s = 6.0;
  EpisodeOptions options;
  options.planning_period_s = s.planning_period_s;
  options.keep_mosaic = false;
  options.scorer.epdms = true;
  ForkingPolicy forking(true), plain(false);
  const EpisodeResult with = RunEpisode(s, forking, options);
  const EpisodeResult without = RunEpisode(s, plain, options);
  ASSERT_TRUE(with.ok) << with.error;
  ASSERT_TRUE(without.ok) << without.error;
  ASSERT_EQ(with.windows.size(), without.windows.size());
  ASSERT_EQ(forking.what_ifs.size(), with.windows.size());
  int futures_differ = 0;
  double alternative_spread = 0.0;
  for (size_t w = 0; w < with.windows.size(); ++w) {
    const scoring::ProposalScore& recorded = with.windows[w].score;
    const std::vector<WhatIf>& what_if = forking.what_ifs[w];
    ASSERT_EQ(what_if.size(), 3u);
    // The given plan's what-if is the recorded window, bit for bit.
    EXPECT_EQ(std::memcmp(&what_if[0].score.pdms, &recorded.pdms, sizeof(double)), 0) << w;
    EXPECT_EQ(what_if[0].score.nc, recorded.nc) << w;
    EXPECT_EQ(what_if[0].score.ttc, recorded.ttc) << w;
    EXPECT_EQ(what_if[0].score.ep, recorded.ep) << w;
    EXPECT_EQ(what_if[0].score.v2.epdms, recorded.v2.epdms) << w;
    EXPECT_EQ(what_if[0].score.states.size(), 41u);
    EXPECT_EQ(what_if[0].executed.size(), 41u);
    // Forking changed nothing: the episode without what-ifs scores the same.
    EXPECT_EQ(recorded.pdms, without.windows[w].score.pdms) << w;
    EXPECT_EQ(with.windows[w].X_W_ego.x, without.windows[w].X_W_ego.x) << w;
    futures_differ += !SameFutures(what_if[0].futures, what_if[1].futures);
    alternative_spread += std::abs(what_if[0].score.ep - what_if[1].score.ep) +
                          std::abs(what_if[0].executed.back().x_m - what_if[2].executed.back().x_m);
  }
  EXPECT_EQ(with.cls.score, without.cls.score);
  EXPECT_GT(alternative_spread, 0.0);  // the alternatives are really other plans
  if (mode == scenarios::EvalMode::kClosedLoopReactive) {
    EXPECT_GT(futures_differ, 0);  // traffic reacts to a slower ego in its fork
  } else {
    EXPECT_EQ(futures_differ, 0);  // the log is every plan's future
  }
}

TEST(WhatIf, ForkedPlanScoresWhatTheNonReactiveWindowRecords) {
  ExpectForkedScoreIsTheWindowsScore(scenarios::EvalMode::kClosedLoopNonReactive);
}

TEST(WhatIf, ForkedPlanScoresWhatTheReactiveWindowRecords) {
  ExpectForkedScoreIsTheWindowsScore(scenarios::EvalMode::kClosedLoopReactive);
}

}  // namespace
}  // namespace wrft::harness
