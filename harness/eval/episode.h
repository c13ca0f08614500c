// One closed-loop episode (DESIGN.md, "The closed loop"): SUMO steps at 0.1 s; every planning
// period the policy plans from what it may see; the plan is scored NAVSIM-style against the agent
// futures of the suite's mode; the LQR tracker and bicycle model execute it until the next plan.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/eval/closed_loop_score.h"
#include "harness/eval/policy.h"
#include "harness/sim/sumo_gui_viewer.h"
#include "scenarios/scenario.h"
#include "scoring/path.h"
#include "scoring/pdm_scorer.h"

namespace wrft::harness {

struct WindowResult {
  int window = 0;
  double time_s = 0.0;
  scoring::ProposalScore score;  // the plan's PDMS (states cleared)
  Trajectory plan_ego;
  Pose2 X_W_ego;  // ego pose at planning time
  DrivingCommand command = DrivingCommand::kStraight;
};

struct EpisodeResult {
  std::string scenario;
  std::string family;
  std::vector<std::string> tags;
  std::string mode;
  std::string policy;
  bool ok = true;
  std::string error;  // when !ok: why the scenario failed (recorded, the suite goes on)
  // The policy broke its contract (PolicyContractError): the suite runner stops after this one.
  bool policy_broken = false;
  std::vector<WindowResult> windows;
  std::vector<Pose2> executed_world;  // ego rear-axle poses at 10 Hz
  // Episode metrics.
  int at_fault_collisions = 0;    // windows whose plan had an at-fault collision (NC < 1)
  int executed_collisions = 0;    // 0.1 s steps where the executed ego box overlapped an agent
  std::vector<CollisionEvent> collision_events;  // one per agent per contact
  // nuPlan's closed-loop score of the episode ("CLS-NR" / "CLS-R"; empty name in open loop).
  std::string cls_name;
  ClosedLoopScore cls;
  double off_road_s = 0.0;        // time with an ego corner outside the drivable area
  double reversing_s = 0.0;       // time the ego drove backwards (body speed below -0.1 m/s)
  double route_completion = 0.0;  // progress along the route centerline / its length, [0, 1]
  int comfort_violations = 0;     // windows with C = 0
  double min_ttc_s = 0.0;         // smallest time to collision seen (constant velocities), capped
  double mean_pdms = 0.0;
  double mean_epdms = 0.0;  // NAVSIM v2.2's score, mean over windows (0 when not computed)
  int teleports = 0;
  double wall_s = 0.0;
  // Where the wall time went (s): SUMO stepping and snapshots, rendering, the policy, scoring
  // (PDM-Closed reference + PDMS), the rest (recording, set-up, metrics).
  double sumo_s = 0.0, render_s = 0.0, policy_s = 0.0, scoring_s = 0.0;
  double simulated_s = 0.0;
  // For the report: the worst window's scene picture inputs.
  int worst_window = -1;
  std::vector<AgentBox> worst_agents;
  PolicyPlan worst_plan;
  std::vector<uint8_t> worst_mosaic_png;  // camera mosaic when the policy sees images
};

// What one planning tick of a closed-loop episode saw and did, for observers (data collection,
// RFT state gathering). Pointers are valid only during EpisodeObserver::OnTick.
struct TickView {
  int window = 0;
  double time_s = 0.0;
  int step = 0;                              // 0.1 s steps since the episode start
  const Observation* observation = nullptr;  // what the policy saw (frames may be the observer's)
  const render::Frames* frames = nullptr;    // rendered at the observer's rig, or the policy's
  const scoring::ScoringScene* scene = nullptr;  // agents = this window's scoring futures
  const PolicyPlan* plan = nullptr;              // what the policy planned
  const scoring::ProposalScore* score = nullptr;
  // PDM-Closed's plan of this window executed and evaluated against the scene: the reference
  // every plan's EP of this window is normalised against (PdmClosedPlan::reference).
  const scoring::ProposalScore* reference = nullptr;
  const scoring::Path* route_path = nullptr;  // the route centreline (world frame)
};

// Watches an episode. It may ask for camera frames (at its own rig) even when the policy does not.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual const render::RigSpec* Rig() const { return nullptr; }  // nullptr: no frames wanted
  virtual void OnTick(const TickView& tick) = 0;
  // After the episode (executed poses are in result.executed_world).
  virtual void OnEpisodeEnd(const EpisodeResult& /*result*/) {}
};

struct EpisodeOptions {
  double planning_period_s = 0.5;
  bool keep_mosaic = true;
  std::string video_path;  // when set: an MP4 of the episode (BEV and cameras at every window)
  // When set: the episode is shown in sumo-gui as it runs (SumoGuiViewer); scores are unchanged.
  std::optional<SumoGuiOptions> sumo_gui;
  EpisodeObserver* observer = nullptr;  // closed-loop modes only
  // The scorer's settings; its LQR settings also drive the executed tracker and PDM-Closed.
  scoring::ScorerConfig scorer;
};

// The 0.1 s steps of an episode of duration_s, the steps between its planning windows, and the
// windows it plans (one every steps_per_window steps from the first).
int EpisodeSteps(double duration_s);
int StepsPerWindow(double planning_period_s);
int PlanningWindows(double duration_s, double planning_period_s);

// A result that names the scenario (name, family, tags, mode) and the policy, before it runs.
EpisodeResult EpisodeResultFor(const scenarios::ScenarioSpec& scenario, const Policy& policy);
// Never throws for a bad scenario: the error is recorded in the result.
EpisodeResult RunEpisode(const scenarios::ScenarioSpec& scenario, Policy& policy,
                         const EpisodeOptions& options = {});

}  // namespace wrft::harness
