// How far NAVSIM's speed-fit regulariser moves the simulated states of a shipped fixture, against
// the intended first difference (measured once with `wrft score --json --lqr-velocity-fit ...`).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "scoring/scene_json.h"
#include "scoring/trajectory_sim.h"

namespace wrft::scoring {
namespace {

double MaxPositionShiftM(const ScoringScene& scene, const Trajectory& plan) {
  LqrParams navsim, intended;
  intended.velocity_fit = VelocityFit::kIntended;
  const VehicleParams vehicle;
  const auto a = SimulatePlan(scene.ego, plan, 41, 0.1, vehicle, navsim);
  const auto b = SimulatePlan(scene.ego, plan, 41, 0.1, vehicle, intended);
  EXPECT_EQ(a.size(), 41u);
  double worst = 0.0;
  for (size_t k = 0; k < a.size(); ++k)
    worst = std::max(worst, std::hypot(a[k].x_m - b[k].x_m, a[k].y_m - b[k].y_m));
  return worst;
}

TEST(VelocityFitFixture, StatesOfTheBatchFixtureMoveByTheMeasuredAmount) {
  const std::string dir = WRFT_SCORE_FIXTURES_DIR;
  const ScoringScene scene = LoadSceneFile(dir + "/two_lane_parked_car.scene.json");
  std::ifstream in(dir + "/batch.plans.jsonl");
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<Trajectory> plans = ParseTrajectoryJsonLines(text.str(), "batch.plans.jsonl");
  ASSERT_GE(plans.size(), 4u);
  // Constant 10 m/s: every acceleration is 0 under both regularisers.
  EXPECT_LT(MaxPositionShiftM(scene, plans[0]), 1e-9);
  // Braking to a stop within 2 s (plan 2) and a left curve at 10 m/s (plan 3).
  EXPECT_NEAR(MaxPositionShiftM(scene, plans[2]), 0.015939, 1e-6);
  EXPECT_NEAR(MaxPositionShiftM(scene, plans[3]), 0.011993, 1e-6);
}

}  // namespace
}  // namespace wrft::scoring
