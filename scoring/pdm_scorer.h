// The PDM Score of NAVSIM v1.1 (docs/scoring.md): each plan is upsampled and executed by the
// LQR tracker and bicycle model, then judged for no at-fault collision (NC), drivable area (DAC),
// driving direction (DDC), time to collision (TTC), comfort (C) and ego progress (EP) against the
// PDM-Closed reference. A pure function of the scene and the plans; batch-capable.
#pragma once

#include <array>
#include <limits>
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

// NAVSIM v2.2's columns where they differ from v1.1's, and the new ones (docs/scoring.md).
struct ExtendedScores {
  bool computed = false;  // false when the scorer ran with config.epdms off
  double nc = 0.0;   // v1.1's NC and DAC, copied so the human filter can lift them for EPDMS
  double dac = 0.0;  // alone (the PDMS columns stay v1.1's)
  double ddc = 0.0;  // a multiplier now; steps inside an intersection do not count
  double tlc = 0.0;  // traffic-light compliance: 0 if the ego box touches a red connector
  double lk = 0.0;   // lane keeping
  double hc = 0.0;   // history comfort: the v2.2 checks on the ego's history + the plan
  double ttc = 0.0;  // TTC over steps 0 .. 31 only
  double ep = 0.0;   // v2.2's normalisation (1 before it)
  double ec = std::numeric_limits<double>::quiet_NaN();  // NaN: no previous plan
  double epdms = 0.0;
  int red_light_step = -1;     // first step touching a red connector
  int lane_departure_step = -1;  // step at which LK fell to 0
  ComfortResult history_comfort;
};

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
  ExtendedScores v2;             // when config.epdms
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
  // EPDMS's EP is normalised against reference_v2 (PDM-Closed's v2.2 choice) when given.
  std::vector<ProposalScore> ScorePlans(const ProposalScore& reference,
                                        const std::vector<Trajectory>& plans_ego,
                                        const ProposalScore* reference_v2 = nullptr) const;

  // EP over a set compared jointly (PDM-Closed's own proposals), then PDMS.
  void NormaliseProgress(std::vector<ProposalScore>* proposals) const;
  // NC * DAC * weighted sum, from the sub-scores.
  double CombinePdms(const ProposalScore& s) const;
  // NC DAC DDC TLC x the v2.2 weighted sum, EC and its weight dropped while EC is NaN.
  double CombineEpdms(const ProposalScore& s) const;
  // NC DAC DDC TLC of v2.2: what masks progress in its EP normalisation.
  double EpdmsMultiplier(const ProposalScore& s) const;

  // A scorer of the same scene, map index, centerline and settings that judges plans against
  // `agents` instead of the scene's (PDM-Closed's own constant-velocity forecast), as NAVSIM's
  // PDM-Closed judges its proposals: no ego history (HC is 1) and the red lights of frame 0
  // held over the horizon. Cheap: the map index is shared. Outlives neither this scorer's scene.
  std::unique_ptr<PdmScorer> WithAgents(std::vector<AgentTrack> agents) const;

  const ScoringScene& scene() const { return scene_; }
  const ScorerConfig& config() const { return config_; }
  const MapIndex& map_index() const { return *index_; }
  const Centerline& centerline() const { return centerline_; }

 private:
  struct AgentGeometry;
  PdmScorer(const PdmScorer& base, std::vector<AgentTrack> agents);
  std::unique_ptr<AgentGeometry> BuildAgentGeometry(const std::vector<AgentTrack>& tracks) const;

  const ScoringScene& scene_;
  ScorerConfig config_;
  std::shared_ptr<const MapIndex> index_;
  Centerline centerline_;
  const std::vector<AgentTrack>* tracks_ = nullptr;  // scene_.agents or owned_tracks_
  std::unique_ptr<std::vector<AgentTrack>> owned_tracks_;
  std::unique_ptr<AgentGeometry> agents_;
  std::vector<SimState> history_states_;  // HC's resampled ego history (the same for every plan)
  // TLC: per 0.5 s frame, the polygons of the red lane connectors.
  std::vector<std::vector<const std::vector<Point2>*>> red_rings_per_frame_;

  // The v2.2 columns of one simulated proposal, from the per-step flags EvaluateStates made.
  void EvaluateExtended(const std::vector<Pose2>& centers,
                        const std::vector<std::array<Point2, 4>>& corners,
                        const std::vector<char>& oncoming,
                        const std::vector<char>& center_in_intersection, ProposalScore* out) const;
};

}  // namespace wrft::scoring
