// Driving policies in the closed loop. A policy declares what it needs (camera images, the
// privileged scene); its Observation carries only that (NAVSIM's agent / sensor-config idea).
// Plans are in the ego frame at planning time, 8 x 0.5 s by default.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/ego_state.h"
#include "core/route.h"
#include "core/trajectory.h"
#include "harness/eval/tracker_inverse.h"
#include "render/renderer.h"
#include "scoring/scene.h"
#include "scoring/scorer_config.h"

namespace wrft::harness {

class PlanForker;  // harness/eval/what_if.h

struct Observation {
  double time_s = 0.0;
  EgoState ego;
  DrivingCommand command = DrivingCommand::kStraight;
  const render::Frames* frames = nullptr;        // when the policy needs images
  const scoring::ScoringScene* scene = nullptr;  // when the policy is privileged
  // The run's scorer settings, its vehicle and LQR tracker (what executes the plan) among them.
  const scoring::ScorerConfig* scorer_config = nullptr;
  // Closed-loop episodes: what-ifs of other plans at this window (valid only during Plan()).
  PlanForker* forker = nullptr;
};

// What a learned policy's lead head reads off its images (model/worldrft_policy.h's LeadEstimate):
// the chance of an object in the ego's path within 60 m, its gap along the path from the rear axle
// to its rear (m), its ground speed (m/s).
struct PlanLead {
  double probability = 0.0;
  double gap_m = 0.0;
  double speed_mps = 0.0;
};

struct PolicyPlan {
  Trajectory traj_ego;
  std::optional<Point2> target_mu_m, target_b_m;  // WorldRFT's target region
  std::vector<Point2> path_ego;                   // WorldRFT's spatial path
  std::optional<PlanLead> lead;                   // WorldRFT's lead head (config.lead_head)
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string Name() const = 0;
  virtual bool NeedsImages() const { return false; }
  virtual bool Privileged() const { return false; }
  // The rig the policy's images are rendered with (when NeedsImages()).
  virtual const render::RigSpec* Rig() const { return nullptr; }
  virtual PolicyPlan Plan(const Observation& observation) = 0;
  // SUMO drives the ego (sumo-expert): the episode records the drive, then scores each window's
  // next 4 s as the plan.
  virtual bool DrivenBySumo() const { return false; }
  // The files whose bytes make the plans (a checkpoint, a TorchScript module): a run records
  // their checksums, so a result names the weights it came from and a resume cannot mix two.
  virtual std::vector<std::string> WeightFiles() const { return {}; }
};

// `plan_ego` (made for observation o) shaped for the LQR tracker (tracker_inverse.h) with the
// run's vehicle and tracker (o.scorer_config; the defaults without one).
Trajectory ShapeForTracker(const Observation& o, const Trajectory& plan_ego,
                           const TrackerInverseOptions& options);

// "constant-velocity", "pdm-closed", "pdm-closed-centerline" (PDM-Closed keeping to the lane
// centre unless an offset wins by more than 0.1 PDMS), "sumo-expert", "worldrft" (the shipped RFT
// checkpoint, its plans blended across the path of the one before and shaped for the tracker:
// kShippedInference),
// "worldrft-il" (the shipped imitation checkpoint, before RFT, blended alike),
// "worldrft:<checkpoint>" (a checkpoint's own plans, not blended),
// "torchscript:<file>[@rig[:scale]]" (docs/torchscript-policy.md) or
// "blended:<w>[:time|:path[<scale_m>]]:<policy>" (that policy's plans blended with its previous
// one by the weight w; plan_blend.h) or "ensemble:<w>[:gate<S>]:[<guide policy>]:<policy>" (that
// policy's plans moved by w across the path of the guide's plan of the same tick, gated by the
// paths' distance apart with S; plan_blend.h) or "tracked:<N>[:across]:<policy>" (that policy's
// plans shaped across their path in N steps so that the LQR tracker drives along it, the
// iterates judged by the whole miss or, with across, its part across the path;
// tracker_inverse.h) or "forward:<policy>" (that policy's plans held to forward motion: a pose
// behind the last one kept stands at it; plan_forward.h).
// Throws std::invalid_argument listing the choices.
// A spec "<prefix><rest>" whose prefix was registered goes to that factory with <rest> (the
// Python policies of python/ register "python:" in the wrft executable and the module).
std::unique_ptr<Policy> MakePolicy(const std::string& spec);

using PolicyFactory = std::function<std::unique_ptr<Policy>(const std::string& rest)>;
// Registers (or replaces) the factory of specs starting with `prefix`, e.g. "python:".
void RegisterPolicyFactory(const std::string& prefix, PolicyFactory factory);
// The inference "worldrft" and "worldrft-il" put before their checkpoint's spec
// ("leadstop:0.9:below5:tracked:2:across:blended:0.5:path:": blended across the previous plan's
// path, shaped for the tracker with the shaping judged across the path, then stopped short of a
// lead the lead head says stands; model/weights/README.md, stages AC, AO, AQ and AX).
extern const char* const kShippedInference;
// The shipped WorldRFT checkpoint, or "" when none has been trained and committed yet.
std::string ShippedWorldRftCheckpoint();

}  // namespace wrft::harness
