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

  // Throws std::invalid_argument naming the bad field and its valid range.
  void ValidateOrThrow() const;
};

}  // namespace wrft::scoring
