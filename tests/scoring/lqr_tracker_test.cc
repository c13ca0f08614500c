// LQR tracker and profile fits against references with known answers.
#include "scoring/lqr_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scoring/trajectory_sim.h"

namespace wrft::scoring {
namespace {

constexpr double kDt = 0.1;

std::vector<Pose2> StraightReference(double speed_mps, int n = 41) {
  std::vector<Pose2> poses;
  for (int i = 0; i < n; ++i) poses.push_back({speed_mps * kDt * i, 0.0, 0.0});
  return poses;
}

// Counter-clockwise circle of `radius_m` starting at the origin heading +x.
std::vector<Pose2> CircleReference(double radius_m, double speed_mps, int n = 41) {
  std::vector<Pose2> poses;
  for (int i = 0; i < n; ++i) {
    const double phi = speed_mps * kDt * i / radius_m;
    poses.push_back({radius_m * std::sin(phi), radius_m * (1.0 - std::cos(phi)), WrapAngle(phi)});
  }
  return poses;
}

SimState StartState(double speed_mps) {
  SimState s;
  s.vx_mps = speed_mps;
  return s;
}

// Five poses on the x axis (M = 4 displacements, accelerations a_0 .. a_2), solved by hand in
// exact fractions from the normal equations (A^T A + 1e-4 D^T D) x = A^T y with x = [v_0, a_0..a_2].
// NAVSIM's matrix D = [[-1, 0, 0], [0, -1, 1]] gives v_0 = 54/5, a = (8, 6, 32); the intended
// first difference D = [[-1, 1, 0], [0, -1, 1]] gives v_0 = 115/11, a = (130, 80, 350) / 11.
std::vector<Pose2> UnevenStraightReference() {
  return {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.5, 0.0, 0.0}, {3.2, 0.0, 0.0}, {5.0, 0.0, 0.0}};
}

TEST(LqrTracker, NavsimVelocityFitMatchesTheHandSolvedCase) {
  LqrParams params;
  ASSERT_EQ(params.velocity_fit, VelocityFit::kNavsim);  // the default
  const ReferenceProfiles p = FitReferenceProfiles(UnevenStraightReference(), kDt, params);
  ASSERT_EQ(p.accel_mps2.size(), 3u);
  EXPECT_NEAR(p.speed_mps[0], 54.0 / 5.0, 1e-9);
  EXPECT_NEAR(p.accel_mps2[0], 8.0, 1e-8);
  EXPECT_NEAR(p.accel_mps2[1], 6.0, 1e-8);
  EXPECT_NEAR(p.accel_mps2[2], 32.0, 1e-8);
  EXPECT_NEAR(p.speed_mps[3], 54.0 / 5.0 + kDt * (8.0 + 6.0 + 32.0), 1e-8);
}

TEST(LqrTracker, IntendedVelocityFitMatchesTheHandSolvedCase) {
  LqrParams params;
  params.velocity_fit = VelocityFit::kIntended;
  const ReferenceProfiles p = FitReferenceProfiles(UnevenStraightReference(), kDt, params);
  EXPECT_NEAR(p.speed_mps[0], 115.0 / 11.0, 1e-9);
  EXPECT_NEAR(p.accel_mps2[0], 130.0 / 11.0, 1e-8);
  EXPECT_NEAR(p.accel_mps2[1], 80.0 / 11.0, 1e-8);
  EXPECT_NEAR(p.accel_mps2[2], 350.0 / 11.0, 1e-8);
}

TEST(LqrTracker, VelocityFitNamesRoundTripAndBadNamesAreRefused) {
  EXPECT_EQ(ParseVelocityFit(VelocityFitName(VelocityFit::kNavsim), "f"), VelocityFit::kNavsim);
  EXPECT_EQ(ParseVelocityFit(VelocityFitName(VelocityFit::kIntended), "f"), VelocityFit::kIntended);
  try {
    ParseVelocityFit("ridge", "scorer.lqr_velocity_fit");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scorer.lqr_velocity_fit"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("navsim | intended"), std::string::npos);
  }
}

TEST(LqrTracker, ProfileFitOfConstantSpeedReturnsThatSpeed) {
  const ReferenceProfiles p = FitReferenceProfiles(StraightReference(10.0), kDt, LqrParams());
  ASSERT_EQ(p.speed_mps.size(), 40u);
  ASSERT_EQ(p.curvature_1pm.size(), 40u);
  for (double v : p.speed_mps) EXPECT_NEAR(v, 10.0, 1e-9);
  for (double a : p.accel_mps2) EXPECT_NEAR(a, 0.0, 1e-9);
  for (double k : p.curvature_1pm) EXPECT_NEAR(k, 0.0, 1e-12);
}

TEST(LqrTracker, ProfileFitOfCircleReturnsItsCurvature) {
  const ReferenceProfiles p = FitReferenceProfiles(CircleReference(30.0, 10.0), kDt, LqrParams());
  // Each chord (2 R sin(dphi / 2) long) points dphi / 2 off the heading h_i the model uses, so the
  // least-squares speed is the chord's projection on h_i: 2 R sin(dphi / 2) cos(dphi / 2) / dt.
  const double dphi = 10.0 * kDt / 30.0;
  const double fitted_speed = 2.0 * 30.0 * std::sin(dphi / 2.0) * std::cos(dphi / 2.0) / kDt;
  for (double v : p.speed_mps) EXPECT_NEAR(v, fitted_speed, 1e-9);
  // dh = v k dt with that speed: k = dphi / (v dt), within 0.01 % of 1 / R.
  const double k_expected = dphi / (fitted_speed * kDt);
  EXPECT_NEAR(k_expected, 1.0 / 30.0, 1e-5);
  for (double k : p.curvature_1pm) EXPECT_NEAR(k, k_expected, 1e-6);
}

TEST(LqrTracker, TracksStraightReference) {
  const std::vector<Pose2> ref = StraightReference(10.0);
  const std::vector<SimState> states =
      TrackReference(StartState(10.0), ref, kDt, VehicleParams(), LqrParams());
  ASSERT_EQ(states.size(), ref.size());
  for (size_t i = 0; i < ref.size(); ++i) {
    // Exact: zero errors give zero commands, and the bicycle model integrates 10 m/s exactly.
    EXPECT_NEAR(states[i].x_m, ref[i].x, 1e-9);
    EXPECT_NEAR(states[i].y_m, 0.0, 1e-12);
    EXPECT_NEAR(states[i].vx_mps, 10.0, 1e-9);
  }
}

struct TrackingErrors {
  double max_position_m = 0.0;
  double max_heading_rad = 0.0;
  double last_second_position_m = 0.0;  // max over the last 10 steps
};

TrackingErrors CurveErrors(double initial_steering_rad) {
  const std::vector<Pose2> ref = CircleReference(30.0, 10.0);
  SimState start = StartState(10.0);
  start.steering_angle_rad = initial_steering_rad;
  const std::vector<SimState> states =
      TrackReference(start, ref, kDt, VehicleParams(), LqrParams());
  TrackingErrors e;
  for (size_t i = 0; i < ref.size(); ++i) {
    const double d = std::hypot(states[i].x_m - ref[i].x, states[i].y_m - ref[i].y);
    e.max_position_m = std::max(e.max_position_m, d);
    e.max_heading_rad =
        std::max(e.max_heading_rad, std::abs(WrapAngle(states[i].heading_rad - ref[i].yaw_rad)));
    if (i + 10 >= ref.size()) e.last_second_position_m = std::max(e.last_second_position_m, d);
  }
  return e;
}

// Why these tolerances: NAVSIM's lateral LQR (Q = diag(1, 10, 0), R = 1, one 1 s horizon, steering
// *rate* as the input, tan(delta) linearised as delta) is what scoring must reproduce, not an
// ideal tracker. Started with the steady-state steering atan(L / R) = 0.103 rad it holds a 30 m
// curve to 0.24 m and 0.018 rad (measured); bounds 0.3 m / 0.03 rad, under a tenth of a lane.
// Started as NAVSIM starts every proposal, with zero steering, the lagged steering lets it swing
// out 1.30 m and 0.117 rad (measured) before turning back; bounds 1.5 m / 0.15 rad, and over the
// last second under 1.0 m (measured 0.89 m, most of it the along-track lag): it does not diverge.
TEST(LqrTracker, TracksThirtyMetreCurveAtTenMetresPerSecond) {
  const TrackingErrors settled = CurveErrors(std::atan(3.089 / 30.0));
  EXPECT_LT(settled.max_position_m, 0.3);
  EXPECT_LT(settled.max_heading_rad, 0.03);
  const TrackingErrors from_zero = CurveErrors(0.0);
  EXPECT_LT(from_zero.max_position_m, 1.5);
  EXPECT_LT(from_zero.max_heading_rad, 0.15);
  EXPECT_LT(from_zero.last_second_position_m, 1.0);
}

TEST(LqrTracker, StoppingController) {
  std::vector<Pose2> ref(41, Pose2{0.0, 0.0, 0.0});
  const ReferenceProfiles p = FitReferenceProfiles(ref, kDt, LqrParams());
  SimState s = StartState(0.1);
  s.steering_angle_rad = 0.05;
  const BicycleCommand cmd = LqrCommand(s, 0, ref, p, kDt, VehicleParams(), LqrParams());
  EXPECT_NEAR(cmd.accel_mps2, -0.5 * (0.1 - p.speed_mps[10]), 1e-12);
  EXPECT_NEAR(cmd.accel_mps2, -0.05, 1e-9);
  EXPECT_EQ(cmd.steering_rate_radps, 0.0);
}

TEST(LqrTracker, LongitudinalGainIsTenElevenths) {
  const std::vector<Pose2> ref = StraightReference(10.0);
  const ReferenceProfiles p = FitReferenceProfiles(ref, kDt, LqrParams());
  const BicycleCommand cmd =
      LqrCommand(StartState(8.0), 0, ref, p, kDt, VehicleParams(), LqrParams());
  EXPECT_NEAR(cmd.accel_mps2, -(10.0 / 11.0) * (8.0 - 10.0), 1e-9);
}

TEST(TrajectorySim, ReferenceInterpolatesPlanInWorld) {
  EgoState ego;
  ego.X_W_rear_axle = {100.0, 50.0, kPi / 2.0};  // facing north
  ego.velocity_body_mps = {10.0, 0.0};
  std::vector<TrajectoryPoint> pts;
  for (int i = 1; i <= 8; ++i) pts.push_back({0.5 * i, 5.0 * i, 0.0, 0.0});
  const std::vector<Pose2> ref = BuildReferencePoses(ego, Trajectory(pts), 41, 0.1);
  ASSERT_EQ(ref.size(), 41u);
  EXPECT_NEAR(ref[0].x, 100.0, 1e-12);
  EXPECT_NEAR(ref[1].y, 51.0, 1e-9);  // 0.1 s of the 10 m/s plan, northwards
  EXPECT_NEAR(ref[40].y, 90.0, 1e-9);
  EXPECT_NEAR(ref[40].x, 100.0, 1e-9);
  EXPECT_NEAR(ref[25].yaw_rad, kPi / 2.0, 1e-12);
}

TEST(TrajectorySim, HeadingIsUnwrappedAcrossPi) {
  EgoState ego;
  ego.X_W_rear_axle = {0.0, 0.0, kPi - 0.05};
  // One pose 0.5 s ahead turned by +0.1 rad: world yaw crosses +pi to -pi + 0.05.
  const std::vector<Pose2> ref =
      BuildReferencePoses(ego, Trajectory({{0.5, 1.0, 0.0, 0.1}}), 6, 0.1);
  // Midway the heading is pi - 0.05 + 0.05 = pi, wrapped to -pi; never the long way round.
  EXPECT_NEAR(std::abs(ref[5].yaw_rad), kPi - 0.05, 1e-9);
  EXPECT_NEAR(std::abs(WrapAngle(ref[2].yaw_rad - (kPi - 0.05 + 0.04))), 0.0, 1e-9);
}

}  // namespace
}  // namespace wrft::scoring
