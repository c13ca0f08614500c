// NAVSIM v1.1's six comfort checks on the simulated ego states (docs/scoring.md, "Comfort").
#pragma once

#include <array>
#include <string>
#include <vector>

#include "scoring/sim_state.h"

namespace wrft::scoring {

struct ComfortBounds {
  // (lower, upper), strict. Source: nuPlan / NAVSIM ego comfort thresholds.
  double lon_accel_min_mps2 = -4.05, lon_accel_max_mps2 = 2.40;
  double lat_accel_max_mps2 = 4.89;
  double jerk_max_mps3 = 8.37;
  double lon_jerk_max_mps3 = 4.13;
  double yaw_accel_max_radps2 = 1.93;
  double yaw_rate_max_radps = 0.95;
};

struct ComfortCheck {
  std::string name;  // lon_accel, lat_accel, jerk, lon_jerk, yaw_accel, yaw_rate
  double min_value = 0.0;
  double max_value = 0.0;
  double lower_bound = 0.0;
  double upper_bound = 0.0;
  bool passed = false;
};

struct ComfortResult {
  std::array<ComfortCheck, 6> checks;
  bool passed = false;  // all six
};

// The Savitzky-Golay windows of the checks and the point the accelerations are taken at; v1.1's
// comfort (C) and v2.2's history comfort (HC) differ only here (docs/scoring.md).
struct ComfortFilters {
  int accel_window = 41;  // lon / lat acceleration smoothing, order 2
  int jerk_window = 41;   // derivative of the window-8 smoothed acceleration, order 2
  // HC shifts the longitudinal acceleration from the rear axle to the box center (nuPlan's
  // rigid-body formula): ax_c = ax + d (yaw_rate^2 + yaw_accel), d = this many m (0: none).
  double center_shift_m = 0.0;
};

// NAVSIM v1.1's filters.
inline ComfortFilters V1ComfortFilters() { return {}; }
// NAVSIM v2.2's history comfort: windows 8 and 15, accelerations at the center 1.461 m ahead.
inline ComfortFilters V2HistoryComfortFilters(double rear_axle_to_center_m) {
  return {8, 15, rear_axle_to_center_m};
}

// states are at spacing dt_s (0.1 s in NAVSIM).
ComfortResult EvaluateComfort(const std::vector<SimState>& states, double dt_s,
                              const ComfortBounds& bounds,
                              const ComfortFilters& filters = V1ComfortFilters());

}  // namespace wrft::scoring
