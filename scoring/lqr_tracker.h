// NAVSIM's LQR trajectory tracker: least-squares speed and curvature profiles fitted once over the
// whole reference, then per step a longitudinal speed controller and a lateral LQR on
// (lateral error, heading error, steering angle). See docs/scoring.md.
#pragma once

#include <string>
#include <vector>

#include "core/pose2.h"
#include "scoring/bicycle_model.h"
#include "scoring/sim_state.h"
#include "scoring/vehicle_params.h"

namespace wrft::scoring {

// The regulariser of the speed fit. NAVSIM's code (every release up to v2.2) builds its "banded
// difference matrix" by writing the -1 diagonal over the +1 band, so its penalty is
// a_0^2 + .. + a_{N-2}^2 + (a_N - a_{N-1})^2 (mostly a ridge); `kIntended` is the first difference
// sum (a_{j+1} - a_j)^2 that NAVSIM's comment describes. docs/scoring.md says why the default is
// NAVSIM's.
enum class VelocityFit { kNavsim, kIntended };
const char* VelocityFitName(VelocityFit fit);  // "navsim" / "intended"
// Throws std::invalid_argument naming `field` and the allowed values.
VelocityFit ParseVelocityFit(const std::string& text, const std::string& field);

struct LqrParams {
  int horizon_steps = 10;  // 1 s at 0.1 s
  double q_longitudinal = 10.0;
  double r_longitudinal = 1.0;
  double q_lateral_error = 1.0;
  double q_heading_error = 10.0;
  double q_steering = 0.0;
  double r_lateral = 1.0;
  double stopping_speed_mps = 0.2;  // below it, with the reference, use the stopping controller
  double stopping_gain = 0.5;
  double jerk_penalty = 1e-4;  // speed fit regulariser weight (see VelocityFit)
  VelocityFit velocity_fit = VelocityFit::kNavsim;
  double curvature_rate_penalty = 1e-2;
  double initial_curvature_penalty = 1e-10;
};

struct ReferenceProfiles {
  std::vector<double> speed_mps;            // M = poses - 1 values
  std::vector<double> accel_mps2;           // M - 1
  std::vector<double> curvature_1pm;        // M
  std::vector<double> curvature_rate_1pms;  // M - 1
};

// Fits the profiles to consecutive reference poses spaced dt_s apart (at least 3 poses).
ReferenceProfiles FitReferenceProfiles(const std::vector<Pose2>& reference_poses, double dt_s,
                                       const LqrParams& params);

// The command at step k (0 <= k < poses - 1) from `current` towards reference pose k.
BicycleCommand LqrCommand(const SimState& current, int k, const std::vector<Pose2>& reference_poses,
                          const ReferenceProfiles& profiles, double dt_s,
                          const VehicleParams& vehicle, const LqrParams& params);

// Tracks the reference from `initial` with the bicycle model: returns reference_poses.size()
// states, the first being `initial`.
std::vector<SimState> TrackReference(const SimState& initial,
                                     const std::vector<Pose2>& reference_poses, double dt_s,
                                     const VehicleParams& vehicle, const LqrParams& params);

}  // namespace wrft::scoring
