// Comfort signals: Savitzky-Golay filtered accelerations, jerks and yaw derivatives.
#include "scoring/comfort.h"

#include <algorithm>
#include <cmath>

#include "core/pose2.h"
#include "scoring/savgol.h"

namespace wrft::scoring {

namespace {

double Round8(double v) { return std::nearbyint(v * 1e8) / 1e8; }

ComfortCheck Check(const char* name, const std::vector<double>& signal, double lo, double hi) {
  ComfortCheck c{name, 0.0, 0.0, lo, hi, true};
  c.min_value = c.max_value = Round8(signal.front());
  for (double v : signal) {
    const double r = Round8(v);
    c.min_value = std::min(c.min_value, r);
    c.max_value = std::max(c.max_value, r);
    c.passed = c.passed && r > lo && r < hi;
  }
  return c;
}

}  // namespace

ComfortResult EvaluateComfort(const std::vector<SimState>& states, double dt_s,
                              const ComfortBounds& b, const ComfortFilters& f) {
  const size_t n = states.size();
  std::vector<double> ax(n), ax_center(n), ay(n), accel_norm(n), heading(n);
  for (size_t i = 0; i < n; ++i) {
    ax[i] = states[i].ax_mps2;
    const double w = states[i].yaw_rate_radps;
    ax_center[i] = f.center_shift_m == 0.0
                       ? ax[i]
                       : ax[i] + f.center_shift_m * (w * w + states[i].yaw_accel_radps2);
    ay[i] = states[i].ay_mps2;
    accel_norm[i] = std::hypot(ax[i], ay[i]);
    heading[i] = i == 0 ? states[0].heading_rad
                        : heading[i - 1] + WrapAngle(states[i].heading_rad - heading[i - 1]);
  }
  // Every filter output is rounded to 8 decimals, the window-8 smoothing too (NAVSIM rounds the
  // smoothed acceleration before differentiating it).
  const auto jerk = [&](const std::vector<double>& accel) {
    std::vector<double> smoothed = SavgolFilter(accel, 8, 2, 0, dt_s);
    for (double& v : smoothed) v = Round8(v);
    return SavgolFilter(smoothed, f.jerk_window, 2, 1, dt_s);
  };
  ComfortResult r;
  r.checks[0] = Check("lon_accel", SavgolFilter(ax_center, f.accel_window, 2, 0, dt_s),
                      b.lon_accel_min_mps2, b.lon_accel_max_mps2);
  r.checks[1] = Check("lat_accel", SavgolFilter(ay, f.accel_window, 2, 0, dt_s),
                      -b.lat_accel_max_mps2, b.lat_accel_max_mps2);
  r.checks[2] = Check("jerk", jerk(accel_norm), -b.jerk_max_mps3, b.jerk_max_mps3);
  r.checks[3] = Check("lon_jerk", jerk(ax_center), -b.lon_jerk_max_mps3, b.lon_jerk_max_mps3);
  r.checks[4] = Check("yaw_accel", SavgolFilter(heading, 5, 3, 2, dt_s), -b.yaw_accel_max_radps2,
                      b.yaw_accel_max_radps2);
  r.checks[5] = Check("yaw_rate", SavgolFilter(heading, 5, 2, 1, dt_s), -b.yaw_rate_max_radps,
                      b.yaw_rate_max_radps);
  r.passed = std::all_of(r.checks.begin(), r.checks.end(), [](const auto& c) { return c.passed; });
  return r;
}

}  // namespace wrft::scoring
