// The PDM Score of NAVSIM v1.1 (docs/scoring.md): each plan is upsampled and executed by the
// LQR tracker and bicycle model, then judged for no at-fault collision (NC), drivable area (DAC),
// driving direction (DDC), time to collision (TTC), comfort (C) and ego progress (EP) against the
// PDM-Closed reference. A pure function of the scene and the plans; batch-capable.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/trajectory.h"
#include "scoring/centerline.h"
#include "scoring/comfort.h"
#include "scoring/map_index.h"
#include "scoring/scene.h"
#include "scoring/scorer_config.h"
#include "scoring/sim_state.h"

namespace wrft::scoring {

struct ProposalScore {
  bool valid = true;
  std::string invalid_reason;  // why the plan could not be scored (then every score is 0)
  double nc = 0.0;
  double dac = 0.0;
  double ddc = 0.0;
  double ttc = 0.0;
  double comfort = 0.0;
  double ep = 0.0;  // after normalisation against the reference (1 before it)
  double pdms = 0.0;
  double progress_m = 0.0;  // raw progress along the centerline, before NC * DAC masking
  int collision_step = -1;  // first at-fault collision, -1 if none
  std::string collision_agent_id;
  int ttc_violation_step = -1;
  int off_road_step = -1;  // first NON_DRIVABLE step, -1 if none
  ComfortResult comfort_detail;
  std::vector<SimState> states;  // the simulated ego, num_states steps
};

class PdmScorer {
 public:
  // Prepares the map index, agent geometry and centerline. `scene` must outlive the scorer.
  // Throws std::invalid_argument for a config that fails ValidateOrThrow or a scene without a
  // usable route.
  explicit PdmScorer(const ScoringScene& scene, const ScorerConfig& config = ScorerConfig());
  ~PdmScorer();
  PdmScorer(const PdmScorer&) = delete;
  PdmScorer& operator=(const PdmScorer&) = delete;

  // All metrics of already simulated states (num_states of them); EP is left at 1 and PDMS uses
  // it, so call NormaliseProgress on the set being compared.
  ProposalScore EvaluateStates(std::vector<SimState> states) const;
  // Validates and simulates an ego-frame plan, then EvaluateStates. An invalid plan (non-finite,
  // fewer than 2 poses, times not increasing or not after 0) gives valid = false and zeros.
  ProposalScore EvaluatePlan(const Trajectory& traj_ego) const;

  // NAVSIM's pairing: each plan's EP is normalised against `reference` (PDM-Closed's evaluated
  // trajectory) alone, so scoring plans in one batch equals scoring them one at a time.
  std::vector<ProposalScore> ScorePlans(const ProposalScore& reference,
                                        const std::vector<Trajectory>& plans_ego) const;

  // EP over a set compared jointly (PDM-Closed's own proposals), then PDMS.
  void NormaliseProgress(std::vector<ProposalScore>* proposals) const;
  // NC * DAC * weighted sum, from the sub-scores.
  double CombinePdms(const ProposalScore& s) const;

  const ScoringScene& scene() const { return scene_; }
  const ScorerConfig& config() const { return config_; }
  const MapIndex& map_index() const { return index_; }
  const Centerline& centerline() const { return centerline_; }

 private:
  struct AgentGeometry;
  const ScoringScene& scene_;
  ScorerConfig config_;
  MapIndex index_;
  Centerline centerline_;
  std::unique_ptr<AgentGeometry> agents_;
};

}  // namespace wrft::scoring
