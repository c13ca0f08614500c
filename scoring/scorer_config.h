// Every weight and threshold of the PDM Score, with NAVSIM v1.1's values as the one set of
// defaults (sources: navsim pdm_scorer.py / nuPlan metrics, summarised in docs/scoring.md).
#pragma once

#include <array>

#include "scoring/comfort.h"
#include "scoring/lqr_tracker.h"
#include "scoring/vehicle_params.h"

namespace wrft::scoring {

struct ScorerConfig {
  VehicleParams vehicle;
  LqrParams lqr;
  ComfortBounds comfort;

  int num_states = 41;  // t = 0 .. 4 s
  double dt_s = 0.1;

  // PDMS = NC * DAC * (w_ep EP + w_ttc TTC + w_c C + w_ddc DDC) / (sum of weights).
  double weight_ep = 5.0;
  double weight_ttc = 5.0;
  double weight_comfort = 2.0;
  double weight_ddc = 0.0;  // v1.1: reported, not weighted

  double stopped_speed_mps = 0.05;        // ego / agent "stopped" for NC
  double rear_collision_angle_deg = 150;  // beyond it the agent is behind
  double static_collision_score = 0.5;    // NC for an at-fault hit of a static object
  std::array<double, 4> ttc_lookaheads_s = {0.0, 0.3, 0.6, 0.9};
  double ttc_min_ego_speed_mps = 0.005;
  double ttc_ahead_angle_deg = 30.0;
  double progress_threshold_m = 5.0;  // EP normalises only above this best progress
  double ddc_window_s = 1.0;
  double ddc_full_m = 2.0;  // < 2 m oncoming in the window: 1
  double ddc_half_m = 6.0;  // < 6 m: 0.5, else 0

  // NAVSIM v2.2's EPDMS beside the v1.1 columns (docs/scoring.md, "EPDMS"): NC DAC DDC TLC x
  // (5 EP + 5 TTC + 2 LK + 2 HC + 2 EC) / 16; without a previous plan EC and its weight drop.
  bool epdms = true;
  double epdms_weight_ep = 5.0, epdms_weight_ttc = 5.0, epdms_weight_lk = 2.0,
         epdms_weight_hc = 2.0, epdms_weight_ec = 2.0;
  int ttc_v2_last_lookahead_steps = 9;  // v2.2 checks TTC only at steps k with k + 9 <= 40
  double lane_keeping_max_m = 0.5;      // center farther than this from the centerline ...
  double lane_keeping_max_s = 2.0;      // ... for ceil(2.0 / dt) samples in a row: LK = 0
  double history_dt_s = 0.1;            // HC resamples the ego history at this spacing
  // Two-frame extended comfort: RMS of the difference between this plan's and the previous
  // plan's filtered signals over their common time, inclusive bounds.
  double ec_accel_rms_mps2 = 0.7, ec_jerk_rms_mps3 = 0.5, ec_yaw_rate_rms_radps = 0.1,
         ec_yaw_accel_rms_radps2 = 0.1;
  double ec_max_frame_gap_s = 0.55;  // NAVSIM asserts 0 < gap < 0.55 s
  // The score PDM-Closed drives by when it is the policy: v1.1's PDMS (false) or, as NAVSIM
  // v2.2's PDM-Closed, the EPDMS without EC (true; `wrft run --metric epdms`). Its EP reference
  // inside the scorer always uses both choices, one per metric.
  bool pdm_closed_drives_by_epdms = false;

  // Throws std::invalid_argument naming the bad field and its valid range.
  void ValidateOrThrow() const;
};

}  // namespace wrft::scoring
