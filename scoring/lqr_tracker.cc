// Profile fits (Eigen normal equations) and the per-step LQR law.
#include "scoring/lqr_tracker.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wrft::scoring {

namespace {

// Wraps to (-pi, pi], as atan2(sin, cos) does.
double WrapPiInclusive(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Solves min ||A x - y||^2 + x^T R x as pinv(A^T A + R) A^T y. A^T A + R is symmetric positive
// definite for both fits (each column of A is non-zero or regularised), where the pseudo-inverse
// is the inverse and Cholesky is exact; a rank-revealing solve covers anything else.
Eigen::VectorXd RegularisedLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& y,
                                        const Eigen::MatrixXd& R) {
  Eigen::MatrixXd normal = R;
  normal.selfadjointView<Eigen::Lower>().rankUpdate(A.transpose());
  normal = normal.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd rhs = A.transpose() * y;
  Eigen::LLT<Eigen::MatrixXd> llt(normal);
  if (llt.info() == Eigen::Success) return llt.solve(rhs);
  return normal.completeOrthogonalDecomposition().solve(rhs);
}

}  // namespace

const char* VelocityFitName(VelocityFit fit) {
  return fit == VelocityFit::kNavsim ? "navsim" : "intended";
}

VelocityFit ParseVelocityFit(const std::string& text, const std::string& field) {
  if (text == "navsim") return VelocityFit::kNavsim;
  if (text == "intended") return VelocityFit::kIntended;
  throw std::invalid_argument(field + ": '" + text +
                              "' is not a velocity fit (navsim | intended)");
}

ReferenceProfiles FitReferenceProfiles(const std::vector<Pose2>& poses, double dt_s,
                                       const LqrParams& params) {
  if (poses.size() < 3) throw std::invalid_argument("FitReferenceProfiles: need at least 3 poses");
  const int M = static_cast<int>(poses.size()) - 1;

  // Speed fit: unknowns [v_0, a_0 .. a_{M-2}], d_i ~ dt * v_i * [cos h_i, sin h_i].
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * M, M);
  Eigen::VectorXd y(2 * M);
  for (int i = 0; i < M; ++i) {
    const double c = std::cos(poses[i].yaw_rad), s = std::sin(poses[i].yaw_rad);
    y(2 * i) = poses[i + 1].x - poses[i].x;
    y(2 * i + 1) = poses[i + 1].y - poses[i].y;
    A(2 * i, 0) = dt_s * c;
    A(2 * i + 1, 0) = dt_s * s;
    for (int j = 1; j <= i; ++j) {  // a_{j-1} contributes to v_i for j - 1 < i
      A(2 * i, j) = dt_s * dt_s * c;
      A(2 * i + 1, j) = dt_s * dt_s * s;
    }
  }
  // Unknown 1 + i is a_i (i = 0 .. M - 2); v_0 is never regularised.
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(M, M);
  auto add_difference = [&](int u, int w) {  // jerk_penalty * (x_w - x_u)^2
    R(u, u) += params.jerk_penalty;
    R(w, w) += params.jerk_penalty;
    R(u, w) -= params.jerk_penalty;
    R(w, u) -= params.jerk_penalty;
  };
  if (params.velocity_fit == VelocityFit::kIntended) {
    for (int j = 1; j + 1 < M; ++j) add_difference(j, j + 1);  // (a_j - a_{j-1})^2
  } else if (M >= 3) {
    // NAVSIM's N x (N + 1) matrix over the N + 1 = M - 1 accelerations: -1 at (r, r) for every
    // row, +1 only at (N - 1, N). Rows 0 .. N - 2 penalise a_r^2, the last (a_N - a_{N-1})^2.
    const int N = M - 2;
    for (int r = 0; r + 1 < N; ++r) R(1 + r, 1 + r) += params.jerk_penalty;
    add_difference(N, N + 1);
  }
  const Eigen::VectorXd speed_solution = RegularisedLeastSquares(A, y, R);

  ReferenceProfiles out;
  out.speed_mps.resize(M);
  out.accel_mps2.assign(speed_solution.data() + 1, speed_solution.data() + M);
  out.speed_mps[0] = speed_solution(0);
  for (int i = 1; i < M; ++i)
    out.speed_mps[i] = out.speed_mps[i - 1] + dt_s * out.accel_mps2[i - 1];

  // Curvature fit: unknowns [k_0, kr_0 .. kr_{M-2}], dh_i ~ dt * v_i * k_i.
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(M, M);
  Eigen::VectorXd dh(M);
  for (int i = 0; i < M; ++i) {
    dh(i) = WrapAngle(poses[i + 1].yaw_rad - poses[i].yaw_rad);
    B(i, 0) = dt_s * out.speed_mps[i];
    for (int j = 1; j <= i; ++j) B(i, j) = dt_s * out.speed_mps[i] * dt_s;
  }
  Eigen::MatrixXd Rk = params.curvature_rate_penalty * Eigen::MatrixXd::Identity(M, M);
  Rk(0, 0) = params.initial_curvature_penalty;
  const Eigen::VectorXd curvature_solution = RegularisedLeastSquares(B, dh, Rk);
  out.curvature_rate_1pms.assign(curvature_solution.data() + 1, curvature_solution.data() + M);
  out.curvature_1pm.resize(M);
  out.curvature_1pm[0] = curvature_solution(0);
  for (int i = 1; i < M; ++i) {
    out.curvature_1pm[i] = out.curvature_1pm[i - 1] + dt_s * out.curvature_rate_1pms[i - 1];
  }
  return out;
}

BicycleCommand LqrCommand(const SimState& current, int k, const std::vector<Pose2>& poses,
                          const ReferenceProfiles& profiles, double dt_s,
                          const VehicleParams& vehicle, const LqrParams& params) {
  const int M = static_cast<int>(profiles.speed_mps.size());
  const int H = params.horizon_steps;
  const int r = std::min(k + H, M - 1);
  const double v_ref = profiles.speed_mps[r];
  const double v0 = current.vx_mps;

  BicycleCommand cmd;
  if (v_ref <= params.stopping_speed_mps && v0 <= params.stopping_speed_mps) {
    cmd.accel_mps2 = -params.stopping_gain * (v0 - v_ref);
    cmd.steering_rate_radps = 0.0;
    return cmd;
  }
  const double T = H * dt_s;
  cmd.accel_mps2 = -(params.q_longitudinal * T) /
                   (params.q_longitudinal * T * T + params.r_longitudinal) * (v0 - v_ref);

  const Pose2& ref = poses[k];
  const double dx = current.x_m - ref.x, dy = current.y_m - ref.y;
  const double s = std::sin(ref.yaw_rad), c = std::cos(ref.yaw_rad);
  Eigen::Vector3d x0(-dx * s + dy * c, WrapAngle(current.heading_rad - ref.yaw_rad),
                     current.steering_angle_rad);

  Eigen::Matrix3d A_total = Eigen::Matrix3d::Identity();
  Eigen::Vector3d B_total = Eigen::Vector3d::Zero(), g_total = Eigen::Vector3d::Zero();
  const Eigen::Vector3d B_step(0.0, 0.0, dt_s);
  for (int j = 0; j < H; ++j) {
    const double v_j = v0 + cmd.accel_mps2 * dt_s * j;
    const int curvature_index = std::min(k + j, r);  // k[k..r-1], padded with k[r]
    const double kappa = profiles.curvature_1pm[curvature_index];
    Eigen::Matrix3d A_j;
    A_j << 1.0, v_j * dt_s, 0.0, 0.0, 1.0, v_j * dt_s / vehicle.wheel_base_m, 0.0, 0.0, 1.0;
    const Eigen::Vector3d g_j(0.0, -v_j * kappa * dt_s, 0.0);
    A_total = A_j * A_total;
    B_total = A_j * B_total + B_step;
    g_total = A_j * g_total + g_j;
  }
  Eigen::Vector3d z = A_total * x0 + g_total;
  z(1) = WrapPiInclusive(z(1));
  z(2) = WrapPiInclusive(z(2));
  const Eigen::Vector3d q(params.q_lateral_error, params.q_heading_error, params.q_steering);
  const double numerator = B_total.dot(q.cwiseProduct(z));
  const double denominator = B_total.dot(q.cwiseProduct(B_total)) + params.r_lateral;
  cmd.steering_rate_radps = -numerator / denominator;
  return cmd;
}

std::vector<SimState> TrackReference(const SimState& initial, const std::vector<Pose2>& poses,
                                     double dt_s, const VehicleParams& vehicle,
                                     const LqrParams& params) {
  const ReferenceProfiles profiles = FitReferenceProfiles(poses, dt_s, params);
  std::vector<SimState> states;
  states.reserve(poses.size());
  states.push_back(initial);
  for (int k = 0; k + 1 < static_cast<int>(poses.size()); ++k) {
    const BicycleCommand cmd = LqrCommand(states.back(), k, poses, profiles, dt_s, vehicle, params);
    states.push_back(PropagateBicycle(states.back(), cmd, dt_s, vehicle));
  }
  return states;
}

}  // namespace wrft::scoring
