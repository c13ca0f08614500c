// PDM-Closed (NAVSIM's privileged rule-based planner): IDM along the centerline and two lateral
// offsets at five target speeds, against a constant-velocity forecast of the current agents;
// each proposal is executed and scored by the PDM scorer against that same forecast (what
// NAVSIM's PDM-Closed sees, so its choice never depends on the scene's true futures); the best
// proposal wins. It is the EP reference
// of every PDMS and a baseline policy.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/trajectory.h"
#include "scoring/pdm_scorer.h"

namespace wrft::scoring {

struct IdmParams {
  double min_gap_m = 1.0;
  double headway_s = 1.5;
  double accel_max_mps2 = 1.5;
  double decel_max_mps2 = 3.0;  // also the braking clip
  double exponent = 10.0;
};

struct PdmClosedParams {
  // NAVSIM's: the centerline and 1 m to either side.
  std::vector<double> lateral_offsets_m = {0.0, -1.0, 1.0};
  // > 0: an offset proposal is chosen only if it beats the best centerline proposal by more
  // than this (PDMS; EPDMS for the v2 choice) or in the multiplicative terms (NC x DAC; v2: x DDC
  // x TLC), so near-ties keep to the lane's centre. 0: NAVSIM's argmax. The
  // `pdm-closed-centerline` teacher (harness/eval/policy.cc) sets it.
  double centerline_margin = 0.0;
  std::array<double, 5> speed_fractions = {0.2, 0.4, 0.6, 0.8, 1.0};
  double fallback_speed_limit_mps = 15.0;  // when the starting lane has none
  IdmParams idm;
  int proposal_steps = 40;  // scored horizon, 4 s at dt_s
  int output_steps = 50;    // the chosen proposal is extended to 5 s
  double dt_s = 0.1;
  int lead_update_every_steps = 2;
  double forecast_radius_m = 100.0;
  int max_vehicles = 50;
  int max_pedestrians = 25;
  int max_bicycles = 10;
  int max_static_objects = 50;
  // NAVSIM quirks, kept so EP matches NAVSIM: the first IDM step sees a lead at 0 m and 0 m/s
  // (NAVSIM's lead array starts zeroed), which brakes a moving ego by up to decel_max; and each
  // proposal starts at the ego's projection on its path instead of at the ego pose.
  bool navsim_quirks = true;
};

struct PdmClosedPlan {
  Trajectory traj_ego;  // output_steps poses, t = dt .. output_steps * dt
  int chosen = -1;      // index into proposals, by PDMS
  // Scored jointly against PDM-Closed's own constant-velocity forecast of the current agents
  // (path-major: offset, then speed).
  std::vector<ProposalScore> proposals;
  // Each proposal's IDM progress along its own path, m, at steps 0 .. max(proposal_steps,
  // output_steps) (same order as proposals); past proposal_steps each as NAVSIM extends it when
  // it is chosen.
  std::vector<std::vector<double>> progress_m;
  // The chosen proposal tracked from its own reference (its first pose the ego's projection on
  // the proposal's path, as NAVSIM's EP reference starts, with navsim_quirks; the ego pose
  // without) and evaluated by the scene's scorer
  // (true futures): the PDMS EP reference. Its states are not traj_ego's as a policy's plan,
  // which the scorer tracks from the ego pose.
  ProposalScore reference;
  // NAVSIM v2.2 picks its proposal by the EPDMS without EC (when config.epdms): that choice and
  // its evaluation, the EPDMS EP reference.
  int chosen_v2 = -1;
  Trajectory traj_ego_v2;
  ProposalScore reference_v2;
};

PdmClosedPlan PlanPdmClosed(const PdmScorer& scorer, const PdmClosedParams& params = {});

}  // namespace wrft::scoring
