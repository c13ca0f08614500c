// History resampling, two-frame extended comfort and the human filter of EPDMS.
#include "scoring/epdms.h"

#include <cmath>

#include "core/pose2.h"
#include "scoring/savgol.h"

namespace wrft::scoring {

namespace {

double Round8(double v) { return std::nearbyint(v * 1e8) / 1e8; }

std::vector<double> Rounded(std::vector<double> v) {
  for (double& x : v) x = Round8(x);
  return v;
}

// The four EC features of one cropped series: smoothed acceleration magnitude, its jerk, yaw
// rate and yaw acceleration, each rounded to 8 decimals as NAVSIM does.
struct EcFeatures {
  std::vector<double> accel, jerk, yaw_rate, yaw_accel;
};

EcFeatures Features(const std::vector<SimState>& s, size_t first, size_t count, double dt) {
  std::vector<double> accel(count), heading(count);
  for (size_t i = 0; i < count; ++i) {
    const SimState& st = s[first + i];
    accel[i] = std::hypot(st.ax_mps2, st.ay_mps2);
    heading[i] = i == 0 ? st.heading_rad : heading[i - 1] + WrapAngle(st.heading_rad - heading[i - 1]);
  }
  EcFeatures f;
  f.accel = Rounded(SavgolFilter(accel, 8, 2, 0, dt));
  f.jerk = Rounded(SavgolFilter(f.accel, 15, 2, 1, dt));
  f.yaw_rate = Rounded(SavgolFilter(heading, 5, 2, 1, dt));
  f.yaw_accel = Rounded(SavgolFilter(heading, 5, 2, 2, dt));
  return f;
}

double Rms(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / a.size());
}

}  // namespace

std::vector<SimState> HistoryStates(const std::vector<EgoState>& history, double dt_s) {
  if (history.size() < 2) return {};
  const double t0 = history.front().time_s, t1 = history.back().time_s;
  const long n = std::lround((t1 - t0) / dt_s) - 1;
  std::vector<double> heading(history.size());
  for (size_t i = 0; i < history.size(); ++i) {
    const double h = history[i].X_W_rear_axle.yaw_rad;
    heading[i] = i == 0 ? h : heading[i - 1] + WrapAngle(h - heading[i - 1]);
  }
  std::vector<SimState> out;
  size_t seg = 0;
  for (long j = 0; j < n; ++j) {
    const double t = t0 + dt_s * j;
    while (seg + 2 < history.size() && t > history[seg + 1].time_s) ++seg;
    const EgoState& a = history[seg];
    const EgoState& b = history[seg + 1];
    const double span = b.time_s - a.time_s;
    const double u = span > 0.0 ? (t - a.time_s) / span : 0.0;
    auto lerp = [u](double p, double q) { return p + u * (q - p); };
    SimState s;
    s.x_m = lerp(a.X_W_rear_axle.x, b.X_W_rear_axle.x);
    s.y_m = lerp(a.X_W_rear_axle.y, b.X_W_rear_axle.y);
    s.heading_rad = WrapAngle(lerp(heading[seg], heading[seg + 1]));
    s.vx_mps = lerp(a.velocity_body_mps.x, b.velocity_body_mps.x);
    s.vy_mps = lerp(a.velocity_body_mps.y, b.velocity_body_mps.y);
    s.ax_mps2 = lerp(a.acceleration_body_mps2.x, b.acceleration_body_mps2.x);
    s.ay_mps2 = lerp(a.acceleration_body_mps2.y, b.acceleration_body_mps2.y);
    out.push_back(s);
  }
  return out;
}

ComfortResult HistoryComfort(const std::vector<SimState>& history,
                             const std::vector<SimState>& states, const ScorerConfig& config) {
  if (history.empty()) {
    ComfortResult none;
    none.passed = true;
    return none;
  }
  std::vector<SimState> series = history;
  series.insert(series.end(), states.begin(), states.end());
  return EvaluateComfort(series, config.history_dt_s, config.comfort,
                         V2HistoryComfortFilters(config.vehicle.RearAxleToCenterM()));
}

double TwoFrameExtendedComfort(const std::vector<SimState>& current,
                               const std::vector<SimState>& previous, double frame_gap_s,
                               const ScorerConfig& c) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (previous.empty() || current.empty() || !(frame_gap_s > 0.0) ||
      !(frame_gap_s < c.ec_max_frame_gap_s)) {
    return nan;
  }
  const size_t shift = static_cast<size_t>(std::lround(frame_gap_s / c.dt_s));
  if (shift == 0 || previous.size() <= shift || current.size() < previous.size() - shift) return nan;
  const size_t overlap = previous.size() - shift;  // 36 of 41 at 0.5 s
  if (overlap < 2) return nan;
  const EcFeatures now = Features(current, 0, overlap, c.dt_s);
  const EcFeatures before = Features(previous, shift, overlap, c.dt_s);
  const bool ok = Rms(now.accel, before.accel) <= c.ec_accel_rms_mps2 &&
                  Rms(now.jerk, before.jerk) <= c.ec_jerk_rms_mps3 &&
                  Rms(now.yaw_rate, before.yaw_rate) <= c.ec_yaw_rate_rms_radps &&
                  Rms(now.yaw_accel, before.yaw_accel) <= c.ec_yaw_accel_rms_radps2;
  return ok ? 1.0 : 0.0;
}

void ApplyHumanFilter(const ProposalScore& human, ProposalScore* agent) {
  if (human.v2.nc == 0.0) agent->v2.nc = 1.0;
  if (human.v2.dac == 0.0) agent->v2.dac = 1.0;
  if (human.v2.ddc == 0.0) agent->v2.ddc = 1.0;
  if (human.v2.tlc == 0.0) agent->v2.tlc = 1.0;
  if (human.v2.ep == 0.0) agent->v2.ep = 1.0;
  if (human.v2.ttc == 0.0) agent->v2.ttc = 1.0;
  if (human.v2.lk == 0.0) agent->v2.lk = 1.0;
  if (human.v2.hc == 0.0) agent->v2.hc = 1.0;
}

}  // namespace wrft::scoring
