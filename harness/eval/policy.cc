// The built-in policies.
#include "harness/eval/policy.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include "harness/eval/plan_blend.h"
#include "harness/eval/plan_forward.h"
#include "harness/eval/plan_lead_stop.h"
#include "harness/eval/rig_layout.h"
#include "harness/eval/shard.h"
#include "model/torchscript_policy.h"
#include "model/worldrft_policy.h"
#include "scoring/pdm_closed.h"

namespace wrft::harness {

namespace {

// LibTorch intra-op threads: WRFT_TORCH_THREADS (set per worker by --jobs), else every core.
int TorchThreads() {
  if (const char* env = std::getenv("WRFT_TORCH_THREADS")) {
    const int n = std::atoi(env);
    if (n >= 1) return n;
  }
  return ThreadsPerWorker(1);
}

// NAVSIM's constant-velocity agent: straight ahead at the current speed.
class ConstantVelocityPolicy final : public Policy {
 public:
  std::string Name() const override { return "constant-velocity"; }
  PolicyPlan Plan(const Observation& o) override {
    std::vector<TrajectoryPoint> pts;
    const double v = o.ego.velocity_body_mps.x;
    for (int i = 1; i <= 8; ++i) pts.push_back({0.5 * i, v * 0.5 * i, 0.0, 0.0});
    return {Trajectory(std::move(pts)), std::nullopt, std::nullopt, {}, std::nullopt};
  }
};

// PDM-Closed on the privileged scene (its 5 s plan; scoring uses the first 4 s). With
// centerline_only, a 1 m offset proposal wins only by more than kCenterlineMarginPdms over the
// best centerline one (or in NC x DAC): a teacher whose lateral choice flips less often between
// the lane's centre and 1 m beside it from one plan to the next (no memory of the last plan;
// docs/worldrft.md, "The teacher").
class PdmClosedPolicy final : public Policy {
 public:
  explicit PdmClosedPolicy(bool centerline_only = false) {
    if (centerline_only) params_.centerline_margin = kCenterlineMarginPdms;
  }
  std::string Name() const override {
    return params_.centerline_margin > 0.0 ? "pdm-closed-centerline" : "pdm-closed";
  }
  bool Privileged() const override { return true; }
  PolicyPlan Plan(const Observation& o) override {
    const scoring::PdmScorer scorer(*o.scene,
                                    o.scorer_config ? *o.scorer_config : scoring::ScorerConfig());
    scoring::PdmClosedPlan plan = scoring::PlanPdmClosed(scorer, params_);
    const bool by_epdms = scorer.config().epdms && scorer.config().pdm_closed_drives_by_epdms;
    return {by_epdms ? plan.traj_ego_v2 : plan.traj_ego, std::nullopt, std::nullopt, {},
            std::nullopt};
  }

 private:
  static constexpr double kCenterlineMarginPdms = 0.1;
  scoring::PdmClosedParams params_;
};

// The ego as SUMO drives it; its plans are read from the recorded drive by the episode loop.
class SumoExpertPolicy final : public Policy {
 public:
  std::string Name() const override { return "sumo-expert"; }
  bool DrivenBySumo() const override { return true; }
  PolicyPlan Plan(const Observation&) override {
    throw std::logic_error("sumo-expert plans come from the recorded drive");
  }
};

// A user's TorchScript model (docs/torchscript-policy.md for the tensor contract).
class TorchScriptPolicyAdapter final : public Policy {
 public:
  TorchScriptPolicyAdapter(const std::string& file, const std::string& rig, double scale)
      : rig_(render::LoadRig(rig, scale)),
        policy_(model::TorchScriptPolicy::Load(file, TorchThreads())),
        name_("torchscript:" + std::filesystem::path(file).filename().string()),
        file_(file) {}
  std::string Name() const override { return name_; }
  std::vector<std::string> WeightFiles() const override { return {file_}; }
  bool NeedsImages() const override { return true; }
  const render::RigSpec* Rig() const override { return &rig_; }
  PolicyPlan Plan(const Observation& o) override {
    std::vector<const uint8_t*> views;
    int h = 0, w = 0;
    if (rig_.stitched) {
      views.push_back(o.frames->stitched.rgb.data());
      h = o.frames->stitched.height;
      w = o.frames->stitched.width;
    } else {
      for (const render::CameraFrame& f : o.frames->cameras) views.push_back(f.rgb.data());
      h = o.frames->cameras[0].height;
      w = o.frames->cameras[0].width;
    }
    return {policy_->Plan(views, h, w,
                          {o.command, o.ego.velocity_body_mps.x, o.ego.acceleration_body_mps2.x}),
            std::nullopt,
            std::nullopt,
            {},
            std::nullopt};
  }

 private:
  render::RigSpec rig_;
  std::unique_ptr<model::TorchScriptPolicy> policy_;
  std::string name_, file_;
};

// A policy that wraps another and reworks its plans: it needs what the wrapped one needs, loads
// its weights, and is named by a prefix before the wrapped one's name.
class WrappingPolicy : public Policy {
 public:
  WrappingPolicy(std::unique_ptr<Policy> base, std::string name_prefix)
      : base_(std::move(base)), name_prefix_(std::move(name_prefix)) {}
  std::string Name() const override { return name_prefix_ + base_->Name(); }
  bool NeedsImages() const override { return base_->NeedsImages(); }
  bool Privileged() const override { return base_->Privileged(); }
  const render::RigSpec* Rig() const override { return base_->Rig(); }
  std::vector<std::string> WeightFiles() const override { return base_->WeightFiles(); }

 protected:
  std::unique_ptr<Policy> base_;

 private:
  std::string name_prefix_;
};

// A testing aid: another policy's plans shifted sideways by offset_m x (t / 4 s), so a run can
// be made worse on purpose (regression checks must catch it).
class PerturbedPolicy final : public WrappingPolicy {
 public:
  PerturbedPolicy(std::unique_ptr<Policy> base, double offset_m)
      : WrappingPolicy(std::move(base), "perturbed:"), offset_m_(offset_m) {}
  PolicyPlan Plan(const Observation& o) override {
    PolicyPlan p = base_->Plan(o);
    std::vector<TrajectoryPoint> pts = p.traj_ego.points();
    for (TrajectoryPoint& q : pts) q.y_m += offset_m_ * q.t_s / 4.0;
    p.traj_ego = Trajectory(std::move(pts));
    return p;
  }

 private:
  double offset_m_;
};

// Another policy's plans blended with the plan it executed last (plan_blend.h): a temporal
// ensemble of its own outputs. A plan at a time not after the last one's starts a new episode.
// spec_prefix ("blended:<w>:<mode>:") names it before the wrapped policy's name.
class BlendedPolicy final : public WrappingPolicy {
 public:
  BlendedPolicy(std::unique_ptr<Policy> base, const PlanBlendOptions& options,
                const std::string& spec_prefix)
      : WrappingPolicy(std::move(base), spec_prefix), blender_(options) {}
  PolicyPlan Plan(const Observation& o) override {
    PolicyPlan p = base_->Plan(o);
    p.traj_ego = blender_.Blend(p.traj_ego, o.ego.X_W_rear_axle, o.time_s);
    return p;
  }

 private:
  PlanBlender blender_;
};

// Another policy's plans pre-shaped for the LQR tracker that drives them (tracker_inverse.h):
// each plan's poses moved across its path so that the tracked motion runs along that path.
// spec_prefix ("tracked:<n>[:across]:") names it. The vehicle and its tracker are the run's
// (Observation::scorer_config).
class TrackedPolicy final : public WrappingPolicy {
 public:
  TrackedPolicy(std::unique_ptr<Policy> base, int iterations, bool judge_across_only,
                const std::string& spec_prefix)
      : WrappingPolicy(std::move(base), spec_prefix) {
    options_.iterations = iterations;
    options_.judge_across_only = judge_across_only;
  }
  PolicyPlan Plan(const Observation& o) override {
    PolicyPlan p = base_->Plan(o);
    p.traj_ego = ShapeForTracker(o, p.traj_ego, options_);
    return p;
  }

 private:
  TrackerInverseOptions options_;
};

// Another policy's plans held to forward motion (plan_forward.h): a pose behind the last one
// kept stands at it, so the car never backs up. spec_prefix ("forward:") names it.
class ForwardPolicy final : public WrappingPolicy {
 public:
  explicit ForwardPolicy(std::unique_ptr<Policy> base)
      : WrappingPolicy(std::move(base), "forward:") {}
  PolicyPlan Plan(const Observation& o) override {
    PolicyPlan p = base_->Plan(o);
    p.traj_ego = HoldForward(p.traj_ego);
    return p;
  }
};

// Another policy's plans kept behind the lead its lead head sees (plan_lead_stop.h): stopped
// short of one said to move slower than options.standing_below_mps (leadstop:, 3 m/s unless
// below<V>) or short of where it will be at its speed (leadkeep:), that speed read by a
// LeadSpeedReader (the head's, or with track<K> / confirm<K> the lower / higher of the head's and
// its gap track's). The wrapped policy must report a lead (PolicyPlan::lead: a WorldRFT checkpoint
// with the lead head); one without it is refused at its first plan. spec_prefix names it.
class LeadStopPolicy final : public WrappingPolicy {
 public:
  LeadStopPolicy(std::unique_ptr<Policy> base, const LeadStopOptions& options, LeadSpeedCheck check,
                 int track_plans, const std::string& spec_prefix)
      : WrappingPolicy(std::move(base), spec_prefix),
        options_(options),
        speed_(check, track_plans, options.min_probability) {}
  PolicyPlan Plan(const Observation& o) override {
    PolicyPlan p = base_->Plan(o);
    if (!p.lead) {
      throw std::invalid_argument("policy '" + Name() + "': " + base_->Name() +
                                  " reports no lead (it needs a WorldRFT checkpoint whose config "
                                  "has lead_head: true)");
    }
    LeadStopOptions options = options_;
    if (o.scorer_config) options.front_length_m = o.scorer_config->vehicle.front_length_m;
    const double speed_mps = speed_.Read(o.time_s, p.lead->probability, p.lead->gap_m,
                                         p.lead->speed_mps, o.ego.velocity_body_mps.x);
    p.traj_ego = KeepBehindLead(p.traj_ego, p.lead->probability, p.lead->gap_m, speed_mps, options);
    return p;
  }

 private:
  LeadStopOptions options_;
  LeadSpeedReader speed_;
};

// One policy's plans moved by a weight across the path of another's plan of the same tick (an
// output ensemble of two planners; plan_blend.h, BlendWithGuidePlan): the base policy's speed
// profile stays, only its path is pulled towards the guide's. Both see the same images, so they
// render one rig. A gate scale > 0 gates the weight by how far apart the two paths lie, as
// blended's path<S> does. spec_prefix ("ensemble:<w>[:gate<S>]:[<guide>]:") names it.
class EnsemblePolicy final : public WrappingPolicy {
 public:
  EnsemblePolicy(std::unique_ptr<Policy> base, std::unique_ptr<Policy> guide, double weight_guide,
                 double gate_scale_m, const std::string& spec_prefix)
      : WrappingPolicy(std::move(base), spec_prefix), guide_(std::move(guide)) {
    options_.weight_previous = weight_guide;
    options_.mode = PlanBlendMode::kPath;
    options_.gate_scale_m = gate_scale_m;
    const render::RigSpec* a = base_->Rig();
    const render::RigSpec* b = guide_->Rig();
    const bool same_rig =
        a == nullptr || b == nullptr ||
        (a->stitched == b->stitched && a->source == b->source &&
         a->rig.cameras.size() == b->rig.cameras.size() &&
         a->StitchedWidth() == b->StitchedWidth() && a->StitchedHeight() == b->StitchedHeight());
    if (!same_rig) {
      throw std::invalid_argument("policy '" + spec_prefix + base_->Name() + "': the guide '" +
                                  guide_->Name() + "' sees other images than '" + base_->Name() +
                                  "' (another rig); an ensemble renders one rig for both");
    }
  }
  bool NeedsImages() const override { return base_->NeedsImages() || guide_->NeedsImages(); }
  const render::RigSpec* Rig() const override {
    return base_->Rig() != nullptr ? base_->Rig() : guide_->Rig();
  }
  bool Privileged() const override { return base_->Privileged() || guide_->Privileged(); }
  std::vector<std::string> WeightFiles() const override {
    std::vector<std::string> files = base_->WeightFiles();
    for (const std::string& f : guide_->WeightFiles()) files.push_back(f);
    return files;
  }
  PolicyPlan Plan(const Observation& o) override {
    PolicyPlan p = base_->Plan(o);
    const PolicyPlan guide = guide_->Plan(o);
    p.traj_ego = BlendWithGuidePlan(p.traj_ego, guide.traj_ego, options_);
    return p;
  }

 private:
  std::unique_ptr<Policy> guide_;
  PlanBlendOptions options_;
};

class WorldRftPolicyAdapter final : public Policy {
 public:
  explicit WorldRftPolicyAdapter(const std::string& checkpoint) {
    const model::WorldRftConfig cfg = model::CheckpointConfig(checkpoint);
    rig_ = render::LoadRig(cfg.rig, cfg.rig_scale);
    layout_ = LayoutForRig(rig_);
    policy_ = model::WorldRftPolicy::Load(checkpoint, layout_, TorchThreads());
    name_ = "worldrft:" + std::filesystem::path(checkpoint).filename().string();
    checkpoint_ = checkpoint;
  }
  std::string Name() const override { return name_; }
  std::vector<std::string> WeightFiles() const override { return {checkpoint_}; }
  bool NeedsImages() const override { return true; }
  const render::RigSpec* Rig() const override { return &rig_; }
  PolicyPlan Plan(const Observation& o) override {
    std::vector<const uint8_t*> views;
    if (rig_.stitched) {
      views.push_back(o.frames->stitched.rgb.data());
    } else {
      for (const render::CameraFrame& f : o.frames->cameras) views.push_back(f.rgb.data());
    }
    // One adapter drives episode after episode; a plan at a time not after the last one's
    // starts a new episode (the policy's previous frame is forgotten).
    if (!(o.time_s > last_time_s_)) policy_->BeginEpisode();
    last_time_s_ = o.time_s;
    const model::WorldRftPlan p = policy_->Plan(
        views, {o.command, o.ego.velocity_body_mps.x, o.ego.acceleration_body_mps2.x});
    PolicyPlan plan{p.traj_ego, p.target_mu_m, p.target_b_m, p.path_ego, std::nullopt};
    if (p.has_lead) plan.lead = PlanLead{p.lead.probability, p.lead.gap_m, p.lead.speed_mps};
    return plan;
  }

 private:
  double last_time_s_ = std::numeric_limits<double>::infinity();
  std::string name_, checkpoint_;
  render::RigSpec rig_;
  model::CameraLayout layout_;
  std::unique_ptr<model::WorldRftPolicy> policy_;
};

}  // namespace

Trajectory ShapeForTracker(const Observation& o, const Trajectory& plan_ego,
                           const TrackerInverseOptions& options) {
  static const scoring::ScorerConfig kDefaults;
  const scoring::ScorerConfig& config = o.scorer_config ? *o.scorer_config : kDefaults;
  return InvertTracker(o.ego, plan_ego, config.vehicle, config.lqr, options).plan_ego;
}

const char* const kShippedInference = "leadstop:0.9:below5:tracked:2:across:blended:0.5:path:";

std::string ShippedWorldRftCheckpoint() {
  // The RFT checkpoint when shipped, else the imitation one.
  for (const char* name : {"/worldrft_tiny_rft.ckpt", "/worldrft_tiny.ckpt"}) {
    const std::string path = std::string(WRFT_MODEL_WEIGHTS_DIR) + name;
    if (std::filesystem::is_regular_file(path)) return path;
  }
  return "";
}

namespace {

std::mutex& FactoryMutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, PolicyFactory>& Factories() {
  static std::map<std::string, PolicyFactory> factories;
  return factories;
}

// A number that is the whole of `text`, or NaN.
double WholeNumberOrNaN(const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    return used == text.size() ? v : std::numeric_limits<double>::quiet_NaN();
  } catch (const std::exception&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

// A leading "<word><number>:" (the number's first character a digit, so "tracked:" is no
// "track<K>:"): the number (NaN when it does not parse) and *rest past it; false and *rest as it
// was when rest does not start so.
bool NumberedWord(std::string* rest, const std::string& word, double* number) {
  if (rest->rfind(word, 0) != 0 || rest->size() <= word.size() ||
      !std::isdigit(static_cast<unsigned char>((*rest)[word.size()]))) {
    return false;
  }
  const size_t colon = rest->find(':');
  *number = colon == std::string::npos
                ? std::nan("")
                : WholeNumberOrNaN(rest->substr(word.size(), colon - word.size()));
  *rest = colon == std::string::npos ? std::string() : rest->substr(colon + 1);
  return true;
}

// The weight in [0, 1] that opens a wrapper's spec ("<w>:<more>"), with *rest moved past its
// ':'; throws `usage` without one.
double TakeLeadingWeight(std::string* rest, const std::string& usage) {
  const size_t colon = rest->find(':');
  if (colon == std::string::npos) throw std::invalid_argument(usage);
  const double w = WholeNumberOrNaN(rest->substr(0, colon));
  if (!(w >= 0.0 && w <= 1.0)) throw std::invalid_argument(usage);
  *rest = rest->substr(colon + 1);
  return w;
}

}  // namespace

void RegisterPolicyFactory(const std::string& prefix, PolicyFactory factory) {
  const std::lock_guard<std::mutex> lock(FactoryMutex());
  Factories()[prefix] = std::move(factory);
}

std::unique_ptr<Policy> MakePolicy(const std::string& spec) {
  {
    PolicyFactory factory;
    std::string rest;
    {
      const std::lock_guard<std::mutex> lock(FactoryMutex());
      for (const auto& [prefix, f] : Factories()) {
        if (spec.rfind(prefix, 0) == 0) {
          factory = f;
          rest = spec.substr(prefix.size());
        }
      }
    }
    if (factory) return factory(rest);
  }
  if (spec.rfind("python:", 0) == 0) {
    throw std::invalid_argument("policy '" + spec +
                                "': this wrft was built without Python (install python3-dev, "
                                "pybind11-dev and python3-numpy, then rebuild)");
  }
  if (spec == "constant-velocity") return std::make_unique<ConstantVelocityPolicy>();
  if (spec == "pdm-closed") return std::make_unique<PdmClosedPolicy>();
  if (spec == "pdm-closed-centerline") return std::make_unique<PdmClosedPolicy>(true);
  if (spec == "sumo-expert") return std::make_unique<SumoExpertPolicy>();
  if (spec.rfind("perturbed:", 0) == 0) {  // perturbed:<offset_m>:<policy>
    const std::string rest = spec.substr(10);
    const size_t colon = rest.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("policy '" + spec + "': expected perturbed:<offset_m>:<policy>");
    return std::make_unique<PerturbedPolicy>(MakePolicy(rest.substr(colon + 1)),
                                             std::stod(rest.substr(0, colon)));
  }
  if (spec.rfind("blended:", 0) == 0) {  // blended:<w>[:time|:path[<scale_m>]]:<policy>
    const std::string usage = "policy '" + spec +
                              "': expected blended:<w>[:time|:path[<scale_m>]]:<policy>, w in "
                              "[0, 1], scale_m > 0";
    std::string rest = spec.substr(8);
    PlanBlendOptions options;
    options.weight_previous = TakeLeadingWeight(&rest, usage);
    options.mode = PlanBlendMode::kTime;
    const size_t colon = rest.find(':');
    const std::string word = colon == std::string::npos ? "" : rest.substr(0, colon);
    if (word == "time") {
      rest = rest.substr(colon + 1);
    } else if (word.rfind("path", 0) == 0) {
      options.mode = PlanBlendMode::kPath;
      if (word.size() > 4) {
        options.gate_scale_m = WholeNumberOrNaN(word.substr(4));
        if (!(options.gate_scale_m > 0.0)) throw std::invalid_argument(usage);
      }
      rest = rest.substr(colon + 1);
    }
    const std::string prefix = spec.substr(0, spec.size() - rest.size());
    return std::make_unique<BlendedPolicy>(MakePolicy(rest), options, prefix);
  }
  if (spec.rfind("tracked:", 0) == 0) {  // tracked:<iterations>[:across]:<policy>
    const std::string usage = "policy '" + spec +
                              "': expected tracked:<iterations>[:across]:<policy>, iterations 1 "
                              "to 10";
    std::string rest = spec.substr(8);
    const size_t colon = rest.find(':');
    if (colon == std::string::npos) throw std::invalid_argument(usage);
    const double n = WholeNumberOrNaN(rest.substr(0, colon));
    if (!(n >= 1 && n <= 10 && n == std::floor(n))) throw std::invalid_argument(usage);
    rest = rest.substr(colon + 1);
    const bool across = rest.rfind("across:", 0) == 0;
    if (across) rest = rest.substr(7);
    return std::make_unique<TrackedPolicy>(MakePolicy(rest), static_cast<int>(n), across,
                                           spec.substr(0, spec.size() - rest.size()));
  }
  if (spec.rfind("leadstop:", 0) == 0 || spec.rfind("leadkeep:", 0) == 0) {
    // leadstop:<p>[:below<V>][:track<K>|:confirm<K>]:<policy> or leadkeep:<p>[:track<K>]:<policy>
    const bool keep = spec.rfind("leadkeep:", 0) == 0;
    const std::string usage = "policy '" + spec +
                              "': expected leadstop:<p>[:below<V>][:track<K>|:confirm<K>]:<policy> "
                              "or leadkeep:<p>[:track<K>]:<policy>, p in [0, 1] (the lead head's "
                              "least probability), V in (0, 30] m/s, K 2 to 10 plans";
    std::string rest = spec.substr(9);
    LeadStopOptions options;
    options.min_probability = TakeLeadingWeight(&rest, usage);
    double value = 0.0;
    if (keep) {
      options.lead_keeps_speed = true;
      options.standing_below_mps = std::numeric_limits<double>::infinity();
    } else if (NumberedWord(&rest, "below", &value)) {
      if (!(value > 0.0 && value <= 30.0)) throw std::invalid_argument(usage);
      options.standing_below_mps = value;
    }
    LeadSpeedCheck check = LeadSpeedCheck::kHeadOnly;
    int track_plans = 0;
    if (NumberedWord(&rest, "track", &value)) {
      check = LeadSpeedCheck::kLowerOfBoth;
    } else if (!keep && NumberedWord(&rest, "confirm", &value)) {
      check = LeadSpeedCheck::kHigherOfBoth;
    }
    if (check != LeadSpeedCheck::kHeadOnly) {
      if (!(value >= 2 && value <= 10 && value == std::floor(value))) {
        throw std::invalid_argument(usage);
      }
      track_plans = static_cast<int>(value);
    }
    return std::make_unique<LeadStopPolicy>(MakePolicy(rest), options, check, track_plans,
                                            spec.substr(0, spec.size() - rest.size()));
  }
  if (spec.rfind("forward:", 0) == 0) {  // forward:<policy>
    return std::make_unique<ForwardPolicy>(MakePolicy(spec.substr(8)));
  }
  if (spec.rfind("ensemble:", 0) == 0) {  // ensemble:<w>[:gate<S>]:[<guide policy>]:<policy>
    const std::string usage = "policy '" + spec +
                              "': expected ensemble:<w>[:gate<scale_m>]:[<guide policy>]:<policy>,"
                              " w in [0, 1] (the guide's weight), scale_m > 0";
    std::string rest = spec.substr(9);
    const double w = TakeLeadingWeight(&rest, usage);
    double gate_scale_m = 0.0;
    if (NumberedWord(&rest, "gate", &gate_scale_m) && !(gate_scale_m > 0.0)) {
      throw std::invalid_argument(usage);
    }
    if (rest.empty() || rest[0] != '[') throw std::invalid_argument(usage);
    // The guide's spec runs to the ']' that closes its '[' (it may hold brackets of its own).
    size_t close = std::string::npos;
    for (size_t i = 0, depth = 0; i < rest.size(); ++i) {
      if (rest[i] == '[') ++depth;
      if (rest[i] == ']' && --depth == 0) {
        close = i;
        break;
      }
    }
    if (close == std::string::npos || close + 1 >= rest.size() || rest[close + 1] != ':') {
      throw std::invalid_argument(usage);
    }
    const std::string guide = rest.substr(1, close - 1);
    const std::string base = rest.substr(close + 2);
    return std::make_unique<EnsemblePolicy>(MakePolicy(base), MakePolicy(guide), w, gate_scale_m,
                                            spec.substr(0, spec.size() - base.size()));
  }
  if (spec.rfind("torchscript:", 0) == 0) {
    // torchscript:<file>[@rig[:scale]], default the tiny NAVSIM view.
    std::string rest = spec.substr(12), rig = "navsim";
    double scale = 0.0625;
    const size_t at = rest.rfind('@');
    if (at != std::string::npos) {
      rig = rest.substr(at + 1);
      rest = rest.substr(0, at);
      const size_t colon = rig.rfind(':');
      if (colon != std::string::npos) {
        scale = std::stod(rig.substr(colon + 1));
        rig = rig.substr(0, colon);
      }
    }
    return std::make_unique<TorchScriptPolicyAdapter>(rest, rig, scale);
  }
  if (spec == "worldrft" || spec == "worldrft-il") {
    // The shipped policies: a shipped checkpoint's plans, each blended across the path of the
    // one executed before (model/weights/README.md, stage AC), then shaped across its path for
    // the tracker, the iterates judged across it (stages AO, AQ).
    const std::string ckpt = spec == "worldrft"
                                 ? ShippedWorldRftCheckpoint()
                                 : std::string(WRFT_MODEL_WEIGHTS_DIR) + "/worldrft_tiny.ckpt";
    if (ckpt.empty()) {
      throw std::invalid_argument(
          "policy 'worldrft': no trained checkpoint is shipped yet (model/weights/ is empty); "
          "give one as worldrft:<checkpoint>");
    }
    return MakePolicy(kShippedInference + ("worldrft:" + ckpt));
  }
  if (spec.rfind("worldrft:", 0) == 0) {  // a checkpoint's own plans, not blended
    return std::make_unique<WorldRftPolicyAdapter>(spec.substr(9));
  }
  throw std::invalid_argument("unknown policy '" + spec +
                              "'; expected constant-velocity, pdm-closed, pdm-closed-centerline, "
                              "sumo-expert, worldrft, "
                              "worldrft:<checkpoint>, torchscript:<file>[@rig[:scale]], "
                              "blended:<w>[:time|:path[<scale_m>]]:<policy>, "
                              "ensemble:<w>[:gate<scale_m>]:[<guide policy>]:<policy>, "
                              "tracked:<iterations>[:across]:<policy>, forward:<policy>, "
                              "leadstop:<p>[:below<V>][:track<K>|:confirm<K>]:<policy>, "
                              "leadkeep:<p>[:track<K>]:<policy> or "
                              "python:<file.py>:<class>");
}

}  // namespace wrft::harness
