// The RFT loop: gather closed-loop states with the current policy, GRPO on groups sampled there.
#include "harness/train/rft.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <utility>

#include "harness/eval/episode.h"
#include "harness/eval/plan_blend.h"
#include "harness/eval/policy.h"
#include "harness/eval/rig_layout.h"
#include "harness/eval/what_if.h"
#include "harness/train/collision_reward.h"
#include "harness/train/curves.h"
#include "harness/train/data_parallel.h"
#include "harness/train/executed_samples.h"
#include "harness/train/offroad_reward.h"
#include "harness/train/pdms_reward.h"
#include "harness/train/progress_reward.h"
#include "harness/train/reverse_reward.h"
#include "harness/train/rft_settings.h"
#include "harness/train/state_pick.h"
#include "harness/train/tick_sample.h"
#include "model/camera_layout.h"
#include "model/checkpoint.h"
#include "model/grpo.h"
#include "model/networks.h"
#include "model/plan_io.h"
#include "render/rig.h"
#include "scenarios/scenario_loader.h"

namespace wrft::train {

namespace fs = std::filesystem;

namespace {

struct RftState {
  std::vector<uint8_t> rgb;           // [V, H, W, 3]
  std::vector<uint8_t> previous_rgb;  // the previous tick's views; empty at an episode's first
  model::EgoStatusInput ego;
  std::vector<AgentFuture> agents;  // the log's futures (non-reactive reward)
  // --offroad-reward: where the ego stood and the episode's drivable area (shared by its states).
  Pose2 X_W_ego;
  std::shared_ptr<const scoring::PolygonLayer> drivable;
  // --reactive: the group drawn while the episode ran, each sample rewarded against its own SUMO
  // fork with the ego on it, and whether the mean plan collided in its fork.
  std::vector<float> samples_xy;  // [G, T, 2]
  // With --exact-retime and --lateral-spread: the samples' re-timed points minus the mean plan,
  // [G, T, 2] (DrawSamples); empty otherwise.
  std::vector<float> retime_offset;
  std::vector<float> rewards;     // [G, T]
  bool mean_collided = false;
  // --expert-anchor: the privileged expert's plan from this state at the model's poses, [T, 2] m
  // (ego frame); empty without it.
  std::vector<float> expert_xy;
  // --pdms-reward: the window's scoring scene (its agents the futures it is scored against)
  // without its map, and the episode's map, shared by its states (a real network's map is
  // megabytes; every tick of an episode has the same one).
  std::shared_ptr<const scoring::ScoringScene> scene;
  std::shared_ptr<const Map> map;
  scoring::ProposalScore reference;  // --pdms-reward: the window's EP reference (TickView's)
  // --plan-blend: the plan executed at the tick before.
  harness::PreviousPlan previous;
};

// The seed of one state's group noise: the job's seed, the iteration and the state's index in the
// job (episode * states_per_episode + slot), so it does not depend on which rank holds it.
uint64_t StateNoiseSeed(uint64_t seed, int64_t iteration, int64_t state_in_job) {
  return seed * 1000003ULL + static_cast<uint64_t>(iteration) +
         0x9E3779B97F4A7C15ULL * static_cast<uint64_t>(state_in_job + 1);
}

// What a sample's non-reactive reward is made of (RftOptions).
struct RewardTerms {
  CollisionRule rule = CollisionRule::kAnyOverlap;
  double interval_s = 0.5;
  double ttc_reward = 0.0;      // RftOptions::ttc_reward
  double offroad_weight = 0.0;  // RftOptions::offroad_weight with offroad_reward, else 0 (off)
  double reverse_reward = 0.0;  // RftOptions::reverse_reward
  double reverse_tolerance_m = kReverseToleranceM;  // RftOptions::reverse_tolerance_m
  double pdms_weight = 0.0;                         // RftOptions::pdms_reward
  bool pdms_only = false;                           // RftOptions::pdms_reward_only
  int shape_iterations = 0;                         // RftOptions::plan_shape
};

// The non-reactive rewards [G * T] of G samples xy [G, T, 2] from state s: the collision reward
// against the recorded futures, combined with the TTC, off-road and reversing terms by their
// minimum, then the PDMS term on the last point (with pdms_only, that term alone). With
// `collided`, adds the samples whose collision reward alone fails at their last point; with
// `pdms_sum`, adds their PDMS (when the term is on).
std::vector<float> NonReactiveRewards(const float* xy, int G, int T, const RftState& s,
                                      const RewardTerms& terms, int* collided = nullptr,
                                      double* pdms_sum = nullptr) {
  std::vector<float> r = CollisionRewards(xy, G, T, terms.interval_s, s.agents, {}, terms.rule);
  if (collided) {
    for (int g = 0; g < G; ++g) *collided += r[g * T + T - 1] < 0;
  }
  if (terms.pdms_only) {
    std::fill(r.begin(), r.end(), 0.0f);
  } else {
    if (terms.ttc_reward > 0.0)
      CombineByMinimum(r, TimeToCollisionRewards(xy, G, T, terms.interval_s, s.agents),
                       terms.ttc_reward);
    if (terms.offroad_weight > 0.0)
      CombineByMinimum(r, OffRoadRewards(xy, G, T, s.X_W_ego, *s.drivable), terms.offroad_weight);
    if (terms.reverse_reward > 0.0)
      CombineByMinimum(r, ReverseRewards(xy, G, T, terms.reverse_tolerance_m),
                       terms.reverse_reward);
  }
  if (terms.pdms_weight > 0.0) {
    if (!s.scene || !s.map)
      throw std::logic_error("wrft rft: a recorded state has no scoring scene");
    scoring::ScoringScene scene = *s.scene;
    scene.map = *s.map;
    const std::vector<double> pdms =
        SamplePdms(xy, G, T, terms.interval_s, scene, s.reference, {}, terms.shape_iterations);
    if (pdms_sum) {
      for (double v : pdms) *pdms_sum += v;
    }
    AddPdmsRewards(pdms, T, terms.pdms_weight, r.data());
  }
  return r;
}

// Which term of one state's GRPO loss is not finite, and whether its inputs were: the error of a
// run stopped by a non-finite loss (the state's index is its place in the iteration's batch).
std::string NonFiniteGroupMessage(const model::GrpoTerms& t, const torch::Tensor& rewards,
                                  const torch::Tensor& old_log_prob, const torch::Tensor& samples,
                                  int64_t iteration, int epoch, int64_t state,
                                  const std::string& out_path) {
  auto finite = [](const torch::Tensor& x) { return torch::isfinite(x).all().item<bool>(); };
  std::string terms;
  for (const auto& [name, x] : {std::pair<const char*, const torch::Tensor*>{"objective", &t.objective},
                                {"KL", &t.kl},
                                {"reference", &t.reference},
                                {"entropy", &t.entropy},
                                {"rewards", &rewards},
                                {"old log-probabilities", &old_log_prob},
                                {"samples", &samples}}) {
    if (!finite(*x)) terms += std::string(terms.empty() ? "" : ", ") + name;
  }
  return "wrft rft: non-finite GRPO loss at iteration " + std::to_string(iteration + 1) +
         ", epoch " + std::to_string(epoch + 1) + ", state " + std::to_string(state) +
         " of the batch (not finite: " + (terms.empty() ? "the sum" : terms) +
         "); the last good checkpoint is " + out_path + " if one was written";
}

// How a group is drawn (RftOptions::step_noise, RftOptions::speed_spread).
struct Exploration {
  bool step_noise = false;
  double speed_spread = 0.0;
  bool exact_retime = false;  // RftOptions::exact_retime
  double lateral_spread = 0.0;  // RftOptions::lateral_spread, m
  double standing_forward_m = 0.0;  // RftOptions::standing_forward_m
};

// A state's group of G samples around its mean plan mu [T, 2] with the head's spread log_std
// [T, 2], from its own seed: mu + noise (each point's, or the running sum of each step's), and
// with a speed spread also + z * PlanSpeedDirection(mu), z ~ N(0, speed_spread^2) per sample: the
// mean's path driven at 1 + z times its speed, to first order (z drawn after the point noise, so
// the point noise is that of a run without it). [G, T, 2]. With exact_retime and a lateral
// spread, *retime_offset (when given) gets each sample's re-timed points minus mu, [G, T, 2]
// (model::PlanScaleSpread::lateral_centre_offset); otherwise it is left undefined.
torch::Tensor DrawSamples(const torch::Tensor& mu, const torch::Tensor& log_std, int G,
                          const Exploration& e, uint64_t seed,
                          torch::Tensor* retime_offset = nullptr) {
  const int64_t T = mu.size(0);
  auto gen = at::detail::createCPUGenerator(seed);
  const torch::Tensor noise =
      torch::exp(log_std.unsqueeze(0).expand({G, T, 2})) * torch::randn({G, T, 2}, gen);
  torch::Tensor samples =
      mu.unsqueeze(0).expand({G, T, 2}) + (e.step_noise ? model::PointsFromSteps(noise) : noise);
  if (e.speed_spread > 0.0) {
    const torch::Tensor z = e.speed_spread * torch::randn({G, 1, 1}, gen);
    if (e.exact_retime) {
      // Point j at arc length (1 + z) s_j along the mean's own polyline (extended past its
      // ends): the same path at 1 + z times the speed, bends included.
      const torch::Tensor arc = model::StepsFromPoints(mu).norm(2, -1).cumsum(0);  // [T]
      const torch::Tensor retimed = model::PosesAlongPath(
          mu.unsqueeze(0).expand({G, T, 2}), (1.0 + z.view({G, 1})) * arc.unsqueeze(0));
      // (samples - mu) + retimed, in this order: runs from before the offset was kept draw the
      // same samples to the last bit.
      samples = samples - mu.unsqueeze(0) + retimed.narrow(-1, 0, 2);
      if (retime_offset && e.lateral_spread > 0.0)
        *retime_offset = (retimed.narrow(-1, 0, 2) - mu.unsqueeze(0)).contiguous();
    } else {
      samples = samples + z * model::PlanSpeedDirection(mu, e.standing_forward_m).unsqueeze(0);
    }
  }
  if (e.lateral_spread > 0.0) {
    // Drawn after z, so runs without it keep their samples.
    const torch::Tensor w = e.lateral_spread * torch::randn({G, 1, 1}, gen);
    samples = samples + w * model::PlanLateralDirection(mu, e.standing_forward_m).unsqueeze(0);
  }
  return samples.contiguous();
}

// Where --reactive draws its groups: the windows of the episode's states, their ids in the job.
struct ReactiveGroups {
  std::vector<int> windows;        // per state slot, the episode window it is drawn at
  std::vector<int64_t> state_ids;  // per slot, its index in the job (the noise seed)
  uint64_t seed = 0;
  int64_t iteration = 0;
  int G = 10, T = 8;
  double interval_s = 0.5;
  CollisionRule rule = CollisionRule::kAnyOverlap;
  Exploration exploration;
  std::vector<RftState>* out = nullptr;
  int64_t forks = 0;  // plans forked (G + 1 per state: the samples and the mean)
};

// The network being fine-tuned, driving (mean plan, no gradient, BN statistics frozen). With
// `groups`, at each state's window it also draws the state's group and forks SUMO once per sample
// (and once for the mean plan) through the episode's PlanForker: the reactive reward.
class LivePolicy final : public harness::Policy {
 public:
  LivePolicy(model::WorldRft& net, const render::RigSpec& rig, const model::CameraLayout& layout,
             ReactiveGroups* groups = nullptr, double plan_blend = 0.0, int plan_shape = 0)
      : net_(net), rig_(rig), layout_(layout), groups_(groups) {
    shape_.iterations = plan_shape;
    if (plan_blend > 0.0) blender_.emplace(harness::PlanBlendOptions{plan_blend});
  }
  std::string Name() const override { return "worldrft:rft"; }
  bool NeedsImages() const override { return true; }
  const render::RigSpec* Rig() const override { return &rig_; }
  // Keep each window's mean plan [T, 2] and log std [T, 2] in *heads, in window order.
  void RecordHeads(std::vector<std::pair<torch::Tensor, torch::Tensor>>* heads) { heads_ = heads; }
  // With a plan blend: each window's previous executed plan, in window order.
  void RecordPreviousPlans(std::vector<harness::PreviousPlan>* previous) { previous_ = previous; }
  harness::PolicyPlan Plan(const harness::Observation& o) override {
    std::vector<uint8_t> rgb;
    AppendViewsRgb(*o.frames, rig_.stitched, layout_.view_height_px, layout_.view_width_px, &rgb);
    std::vector<const uint8_t*> views;
    const size_t view_bytes =
        static_cast<size_t>(layout_.view_height_px) * layout_.view_width_px * 3;
    for (int v = 0; v < layout_.num_views; ++v) views.push_back(rgb.data() + v * view_bytes);
    torch::NoGradGuard no_grad;
    model::PlanInputs in = model::MakePlanInputs(
        layout_, views, {o.command, o.ego.velocity_body_mps.x, o.ego.acceleration_body_mps2.x});
    in.images = model::ModelImages(net_->config, in.images, previous_images_);
    const model::PlanOutputs out = net_->forward(in, model::kPlanOnly);
    const model::WorldRftPlan p = model::PlanFromOutputs(out, net_->config);
    if (heads_) heads_->push_back({out.traj[0].narrow(-1, 0, 2).clone(), out.traj_log_std[0].clone()});
    if (groups_) {
      for (size_t slot = 0; slot < groups_->windows.size(); ++slot) {
        if (groups_->windows[slot] == window_) DrawGroup(o, out, rgb, slot, p.traj_ego);
      }
    }
    ++window_;
    if (net_->config.previous_frame_input) {
      previous_images_ = in.images.narrow(2, 0, 3).clone();
      previous_rgb_ = std::move(rgb);
    }
    Trajectory executed = p.traj_ego;
    if (blender_) {
      harness::PreviousPlan used;
      executed = blender_->Blend(p.traj_ego, o.ego.X_W_rear_axle, o.time_s, &used);
      if (previous_) previous_->push_back(std::move(used));
    }
    executed = harness::ShapeForTracker(o, executed, shape_);  // --plan-shape (0: as it is)
    // No lead: GRPO's loop runs no lead stop (leadstop: is an inference wrapper, harness/eval).
    return {executed, p.target_mu_m, p.target_b_m, p.path_ego, std::nullopt};
  }

 private:
  void DrawGroup(const harness::Observation& o, const model::PlanOutputs& out,
                 const std::vector<uint8_t>& rgb, size_t slot, const Trajectory& mean_plan) {
    if (!o.forker) throw std::logic_error("wrft rft --reactive: the episode offers no forks");
    const int G = groups_->G, T = groups_->T;
    torch::Tensor offset;
    const torch::Tensor samples = DrawSamples(
        out.traj[0].narrow(-1, 0, 2), out.traj_log_std[0], G, groups_->exploration,
        StateNoiseSeed(groups_->seed, groups_->iteration, groups_->state_ids[slot]), &offset);
    RftState s;
    if (offset.defined())
      s.retime_offset.assign(offset.data_ptr<float>(), offset.data_ptr<float>() + G * T * 2);
    s.rgb = rgb;
    s.previous_rgb = previous_rgb_;
    s.ego = {o.command, o.ego.velocity_body_mps.x, o.ego.acceleration_body_mps2.x};
    s.samples_xy.assign(samples.data_ptr<float>(), samples.data_ptr<float>() + G * T * 2);
    std::vector<Trajectory> plans;
    for (int g = 0; g < G; ++g) {
      plans.push_back(SampleAsPlan(s.samples_xy.data() + g * T * 2, T, groups_->interval_s));
    }
    plans.push_back(mean_plan);
    const std::vector<harness::WhatIf> what_ifs = o.forker->Fork(plans);
    groups_->forks += static_cast<int64_t>(plans.size());
    for (int g = 0; g < G; ++g) {
      const std::vector<float> r =
          CollisionRewards(s.samples_xy.data() + g * T * 2, 1, T, groups_->interval_s,
                           FuturesInEgoFrame(what_ifs[g].futures, o.ego.X_W_rear_axle), {},
                           groups_->rule);
      s.rewards.insert(s.rewards.end(), r.begin(), r.end());
    }
    std::vector<float> mean_xy;
    for (const TrajectoryPoint& pt : mean_plan.points()) {
      mean_xy.push_back(static_cast<float>(pt.x_m));
      mean_xy.push_back(static_cast<float>(pt.y_m));
    }
    s.mean_collided =
        CollisionRewards(mean_xy.data(), 1, T, groups_->interval_s,
                         FuturesInEgoFrame(what_ifs[G].futures, o.ego.X_W_rear_axle), {},
                         groups_->rule)
            .back() < 0;
    groups_->out->push_back(std::move(s));
  }

  model::WorldRft& net_;
  const render::RigSpec& rig_;
  const model::CameraLayout& layout_;
  ReactiveGroups* groups_;
  std::vector<std::pair<torch::Tensor, torch::Tensor>>* heads_ = nullptr;
  int window_ = 0;
  // --plan-blend: the blend of the executed plans, and where each window's previous plan goes.
  std::optional<harness::PlanBlender> blender_;
  std::vector<harness::PreviousPlan>* previous_ = nullptr;
  harness::TrackerInverseOptions shape_;  // --plan-shape
  // previous_frame_input: the last plan's views (one LivePolicy drives one episode).
  torch::Tensor previous_images_;
  std::vector<uint8_t> previous_rgb_;
};

// What a StateRecorder labels each tick with, beside what it always keeps.
struct StateLabels {
  bool drivable_area = false;  // the ego's pose and the episode's drivable polygons
  bool previous_frame = false;  // previous_frame_input: the previous tick's views
  // The privileged expert whose plan from each tick's scene is kept at the model's poses
  // ((i + 1) x interval_s, i < T), as DAgger labels the learner's states; null: none.
  harness::Policy* expert = nullptr;
  bool scoring_scene = false;  // --pdms-reward: a copy of the window's scoring scene
  int T = 8;
  double interval_s = 0.5;
};

// Keeps every tick's views, ego status and futures; with the labels' drivable_area, also the
// ego's pose and the episode's drivable polygons (built from the first tick's map, the world's
// whole map); with an expert, its plan from the tick's scene.
class StateRecorder final : public harness::EpisodeObserver {
 public:
  StateRecorder(const render::RigSpec& rig, const model::CameraLayout& layout,
                std::vector<RftState>* states, const StateLabels& labels)
      : rig_(rig),
        layout_(layout),
        states_(states),
        labels_(labels) {}
  void OnTick(const harness::TickView& t) override {
    RftState s;
    if (labels_.expert) {
      harness::Observation o = *t.observation;
      o.scene = t.scene;
      const Trajectory plan = labels_.expert->Plan(o).traj_ego;
      for (int i = 0; i < labels_.T; ++i) {
        const TrajectoryPoint p = PlanPoseAtTime(plan, (i + 1) * labels_.interval_s);
        s.expert_xy.push_back(static_cast<float>(p.x_m));
        s.expert_xy.push_back(static_cast<float>(p.y_m));
      }
    }
    if (labels_.drivable_area) {
      if (!drivable_) {
        drivable_ = std::make_shared<const scoring::PolygonLayer>(
            scoring::BuildMapIndex(t.scene->map, t.scene->route).drivable);
      }
      s.drivable = drivable_;
      s.X_W_ego = t.observation->ego.X_W_rear_axle;
    }
    if (labels_.scoring_scene) {
      if (!map_) map_ = std::make_shared<const Map>(t.scene->map);
      auto scene = std::make_shared<scoring::ScoringScene>(*t.scene);
      scene->map = Map{};  // the episode's, once, in map_
      s.scene = std::move(scene);
      s.map = map_;
      s.reference = *t.reference;
    }
    AppendViewsRgb(*t.frames, rig_.stitched, layout_.view_height_px, layout_.view_width_px, &s.rgb);
    // One recorder, one episode.
    if (labels_.previous_frame && !states_->empty()) s.previous_rgb = states_->back().rgb;
    const EgoState& ego = t.observation->ego;
    s.ego = {t.observation->command, ego.velocity_body_mps.x, ego.acceleration_body_mps2.x};
    s.agents = FuturesInEgoFrame(*t.scene, ego.X_W_rear_axle);
    states_->push_back(std::move(s));
  }

 private:
  const render::RigSpec& rig_;
  const model::CameraLayout& layout_;
  std::vector<RftState>* states_;
  StateLabels labels_;
  std::shared_ptr<const scoring::PolygonLayer> drivable_;
  std::shared_ptr<const Map> map_;  // --pdms-reward: the episode's map, once
};

}  // namespace

int RunRft(const RftOptions& o, std::ostream& root_out) {
  const ResolvedDistributed where = ResolveDistributed(o.distributed);
  if (o.out_path.empty() || o.init_path.empty())
    throw std::invalid_argument("wrft rft: --init and --out are required");
  if (o.iterations < 1 || o.states_per_iteration < 1 || o.epochs < 1)
    throw std::invalid_argument("wrft rft: --iterations, --states and --epochs must be >= 1");
  // The reward terms only NonReactiveRewards combines (the reactive reward is each fork's collisions).
  for (const auto& [flag, on] : {std::pair<const char*, bool>{"--offroad-reward", o.offroad_reward},
                                 {"--ttc-reward", o.ttc_reward > 0.0},
                                 {"--reverse-reward", o.reverse_reward > 0.0}}) {
    if (on && o.reactive)
      throw std::invalid_argument(std::string("wrft rft: ") + flag +
                                  " is implemented for the non-reactive reward only; drop "
                                  "--reactive or " + flag);
  }
  if (o.offroad_weight != 1.0 && !o.offroad_reward)
    throw std::invalid_argument(
        "wrft rft: --offroad-weight sets what --offroad-reward costs; add --offroad-reward or drop "
        "--offroad-weight");
  if (!(o.offroad_weight > 0.0 && std::isfinite(o.offroad_weight)))
    throw std::invalid_argument("wrft rft: --offroad-weight must be a finite number > 0");
  if (o.along_plan_ratio && o.step_noise)
    throw std::invalid_argument(
        "wrft rft: --along-plan-ratio takes each point's marginal along the plan; it does not "
        "apply to --exploration steps");
  if (o.exact_retime && !(o.speed_spread > 0.0 && o.along_plan_ratio))
    throw std::invalid_argument(
        "wrft rft: --exact-retime re-times the --speed-spread samples and needs "
        "--along-plan-ratio (their offsets across the plan are not Gaussian); add both");
  if (o.reverse_tolerance_m != kReverseToleranceM && !(o.reverse_reward > 0.0))
    throw std::invalid_argument(
        "wrft rft: --reverse-tolerance sets where --reverse-reward starts to cost; add "
        "--reverse-reward or drop --reverse-tolerance");
  if (o.expert_anchor > 0.0 && o.reactive)
    throw std::invalid_argument(
        "wrft rft: --expert-anchor labels the recorded states of the non-reactive episodes only; "
        "drop --reactive or --expert-anchor");
  if (o.pdms_reward > 0.0 && o.reactive)
    throw std::invalid_argument(
        "wrft rft: --pdms-reward scores the samples against the recorded windows of the "
        "non-reactive episodes only; drop --reactive or --pdms-reward");
  if (o.pdms_reward_only && !(o.pdms_reward > 0.0))
    throw std::invalid_argument(
        "wrft rft: --pdms-reward-only keeps the PDMS term alone; add --pdms-reward W (W > 0)");
  if (o.pdms_reward_only && (o.offroad_reward || o.ttc_reward > 0.0 || o.reverse_reward > 0.0))
    throw std::invalid_argument(
        "wrft rft: --pdms-reward-only drops the per-point terms; drop --offroad-reward, "
        "--ttc-reward and --reverse-reward, or --pdms-reward-only");
  if (o.informative_states && o.reactive)
    throw std::invalid_argument(
        "wrft rft: --informative-states chooses among the recorded states of the non-reactive "
        "episodes only; drop --reactive or --informative-states");
  if (!(o.plan_blend >= 0.0 && o.plan_blend <= 1.0))
    throw std::invalid_argument("wrft rft: --plan-blend must be a weight in [0, 1]");
  if (o.plan_blend > 0.0 && o.reactive)
    throw std::invalid_argument(
        "wrft rft: --plan-blend rewards the blended samples against the recorded futures; it is "
        "implemented for the non-reactive reward only; drop --reactive or --plan-blend");
  if (!(o.plan_shape >= 0 && o.plan_shape <= 10))
    throw std::invalid_argument("wrft rft: --plan-shape must be 0 to 10 steps");
  if (o.plan_shape > 0 && o.reactive)
    throw std::invalid_argument(
        "wrft rft: --plan-shape is implemented for the non-reactive episodes only; drop "
        "--reactive or --plan-shape");
  if (o.lateral_spread > 0.0 && !o.along_plan_ratio)
    throw std::invalid_argument(
        "wrft rft: --lateral-spread credits its shifts through the marginal across the plan, "
        "which needs --along-plan-ratio; add it");
  for (const auto& [flag, value] :
       {std::pair<const char*, double>{"--speed-spread", o.speed_spread},
        {"--progress-reward", o.progress_reward},
        {"--std-floor", o.std_floor},
        {"--reference-across", o.reference_across},
        {"--lateral-spread", o.lateral_spread},
        {"--ttc-reward", o.ttc_reward},
        {"--reverse-reward", o.reverse_reward},
        {"--reverse-tolerance", o.reverse_tolerance_m},
        {"--standing-forward", o.standing_forward_m},
        {"--behind-start-penalty", o.behind_start_penalty},
        {"--expert-anchor", o.expert_anchor},
        {"--pdms-reward", o.pdms_reward}}) {
    if (!(value >= 0.0 && std::isfinite(value)))
      throw std::invalid_argument(std::string("wrft rft: ") + flag + " must be a finite number >= 0");
  }
  torch::set_num_threads(o.threads > 0 ? o.threads
                                       : std::max(1u, std::thread::hardware_concurrency()));
  const model::WorldRftConfig cfg = model::ReadCheckpointConfig(o.init_path);
  const render::RigSpec rig = render::LoadRig(cfg.rig, cfg.rig_scale);
  const model::CameraLayout layout = harness::LayoutForRig(rig);
  model::WorldRft net = model::LoadCheckpoint(o.init_path, layout);
  model::WorldRft reference = model::LoadCheckpoint(o.init_path, layout);  // frozen
  for (auto& p : reference->parameters()) p.set_requires_grad(false);
  scenarios::SuiteSpec suite = scenarios::LoadSuite(o.suite, o.limit);
  // States from closed-loop episodes with the reward's traffic: the log (non-reactive), or SUMO
  // reacting to the ego (--reactive, whose rewards come from forks of that traffic).
  for (auto& s : suite.scenarios) {
    s.mode = o.reactive ? scenarios::EvalMode::kClosedLoopReactive
                        : scenarios::EvalMode::kClosedLoopNonReactive;
  }
  if (o.states_per_episode < 1 ||
      o.states_per_iteration % (o.states_per_episode * where.world_size) != 0) {
    throw std::invalid_argument("wrft rft: --states " + std::to_string(o.states_per_iteration) +
                                " must be a multiple of --states-per-episode " +
                                std::to_string(o.states_per_episode) + " x the world size " +
                                std::to_string(where.world_size));
  }
  const int episodes_per_iteration = o.states_per_iteration / o.states_per_episode;
  DataParallel dp(where);
  std::ostream& out = dp.RootOnly(root_out);  // rank 0 alone logs and writes
  if (!o.tune_encoder) {
    for (auto& p : net->EncoderParameters()) p.set_requires_grad(false);
  }
  std::vector<torch::Tensor> params;
  for (auto& p : net->parameters())
    if (p.requires_grad()) params.push_back(p);
  torch::optim::AdamW optimizer(params, torch::optim::AdamWOptions(o.lr).weight_decay(0.0));
  int64_t iteration = 0;
  if (o.resume && fs::exists(o.out_path)) {
    model::LoadCheckpointInto(o.out_path, net);
    if (!o.tune_encoder) {  // the policy and the reference share one encoding of the states
      const std::vector<torch::Tensor> mine = net->EncoderParameters();
      const std::vector<torch::Tensor> theirs = reference->EncoderParameters();
      for (size_t i = 0; i < mine.size(); ++i) {
        if (!torch::equal(mine[i], theirs[i])) {
          throw std::invalid_argument(
              "wrft rft: the encoder of '" + o.out_path + "' differs from --init's ('" +
              o.init_path + "'); it was fine-tuned with --tune-encoder: resume it with that flag");
        }
      }
    }
    if (!CheckRftSettings(o, RftSettingsPath(o.out_path))) {
      out << "note: " << RftSettingsPath(o.out_path)
          << " does not exist (a run from before wrft wrote it): its settings are not checked\n";
    }
    iteration = model::LoadOptimizerState(o.out_path, optimizer);
    out << "resuming " << o.out_path << " at iteration " << iteration << "\n";
  } else if (fs::exists(o.out_path)) {
    throw std::invalid_argument("wrft rft: '" + o.out_path +
                                "' exists; add --resume to continue it, or choose another --out");
  }
  if (fs::path(o.out_path).has_parent_path())
    fs::create_directories(fs::path(o.out_path).parent_path());
  if (dp.is_root() && iteration == 0) WriteRftSettings(o, RftSettingsPath(o.out_path));
  dp.BroadcastModule(*net);  // every rank starts from rank 0's parameters and buffers
  const std::string stem = fs::path(o.out_path).replace_extension("").string();
  std::optional<CurveLog> log;
  if (dp.is_root()) {
    std::vector<std::string> columns{"mean_reward", "sample_collision_rate", "mean_collision_rate",
                                     "kl", "entropy", "reference_l2", "clip_fraction", "mean_log_std",
                                     "last_point_spread_m", "episode_pdms", "groups_per_s", "grad_norm"};
    if (o.expert_anchor > 0.0) {  // runs without it keep their CSV
      columns.push_back("expert_l2");
      columns.push_back("expert_l2_last_epoch");
    }
    if (o.pdms_reward > 0.0) columns.push_back("sample_pdms");  // the samples' mean PDMS
    if (o.informative_states) {  // the kept groups with an advantage; all the ticks' share
      columns.push_back("informative_share");
      columns.push_back("candidate_informative_share");
    }
    log.emplace(stem + ".rft.csv", columns, o.resume, iteration + 1);
  }
  const int G = cfg.group_size, T = cfg.traj_points;
  const CollisionRule rule = o.at_fault_reward ? CollisionRule::kAtFault : CollisionRule::kAnyOverlap;
  const Exploration exploration{o.step_noise, o.speed_spread, o.exact_retime, o.lateral_spread,
                                o.standing_forward_m};
  const model::GrpoCoefficients coef{cfg.grpo_clip_eps, cfg.kl_coef, cfg.reference_coef,
                                     cfg.entropy_coef, o.std_floor};
  out << "wrft rft: " << suite.scenarios.size() << " scenarios, G = " << G << ", "
      << o.states_per_iteration << " states per iteration, lr " << o.lr << ", KL " << coef.kl
      << ", reference " << coef.reference << ", entropy " << coef.entropy
      << (o.at_fault_reward ? "; reward: at-fault overlaps" : "; reward: every overlap")
      << (o.offroad_reward ? " and leaving the drivable area" : "");
  if (o.offroad_reward && o.offroad_weight != 1.0) out << " (costing " << o.offroad_weight << ")";
  out << (o.step_noise ? "; samples: Gaussian steps" : "; samples: Gaussian points");
  if (o.speed_spread > 0.0) out << ", speed scaled by 1 + N(0, " << o.speed_spread << "^2) per sample";
  if (o.exact_retime) out << " (re-timed along the path)";
  if (o.along_plan_ratio) out << "; ratios along the plan";
  if (o.standing_forward_m > 0.0)
    out << " (straight ahead where it stands, chords under " << o.standing_forward_m << " m)";
  if (o.lateral_spread > 0.0) out << "; samples shifted sideways by N(0, " << o.lateral_spread << "^2) m (ratios across too)";
  if (o.reference_heading) out << "; the reference term holds the headings too";
  if (o.ttc_reward > 0.0) out << "; reward min -" << o.ttc_reward << " where NAVSIM's TTC fails";
  if (o.reverse_reward > 0.0)
    out << "; reward min -" << o.reverse_reward << " from " << o.reverse_tolerance_m
        << " m behind the start";
  if (o.progress_reward > 0.0) out << "; reward + " << o.progress_reward << " x EP";
  if (o.pdms_reward > 0.0)
    out << (o.pdms_reward_only ? "; reward (alone): " : "; reward + ") << o.pdms_reward
        << " x each sample's PDMS against its window";
  if (o.std_floor > 0.0) out << ", group std floored at " << o.std_floor;
  if (o.reference_across > 0.0) out << "; + " << o.reference_across << " x the offset across the reference path";
  if (o.behind_start_penalty > 0.0)
    out << "; + " << o.behind_start_penalty << " x the mean plan's squared distance behind its start";
  if (o.expert_anchor > 0.0) out << "; + " << o.expert_anchor << " x the squared distance to PDM-Closed's plan";
  if (o.plan_blend > 0.0)
    out << "; plans blended across the previous one's path by " << o.plan_blend
        << ", samples rewarded as executed";
  if (o.plan_shape > 0)
    out << "; plans shaped for the tracker in " << o.plan_shape
        << " steps (tracked:N:), the PDMS term scores the samples shaped alike";
  out << (o.tune_encoder ? "; every parameter trains\n"
                         : "; the planner trains, the encoder stays --init's\n");
  net->eval();  // BatchNorm statistics stay those of imitation; gradients still flow
  reference->eval();
  // --expert-anchor: the privileged expert that labels every recorded state (one per process;
  // PDM-Closed plans from the scene alone, so one serves every episode).
  std::unique_ptr<harness::Policy> expert;
  if (o.expert_anchor > 0.0) expert = harness::MakePolicy("pdm-closed");
  const StateLabels labels{
      o.offroad_reward,   cfg.previous_frame_input, expert.get(), o.pdms_reward > 0.0, T,
      cfg.traj_interval_s};
  const RewardTerms reward_terms{rule,
                                 cfg.traj_interval_s,
                                 o.ttc_reward,
                                 o.offroad_reward ? o.offroad_weight : 0.0,
                                 o.reverse_reward,
                                 o.reverse_tolerance_m,
                                 o.pdms_reward,
                                 o.pdms_reward_only,
                                 o.plan_shape};
  // --informative-states: a candidate's id in the job is episode * kTickStride + its window.
  constexpr int64_t kTickStride = int64_t{1} << 20;
  while (iteration < o.iterations) {
    // States from closed-loop episodes of the current policy: the job draws the iteration's
    // scenarios from (seed, iteration); rank r drives episodes r, r + W, ... and keeps
    // states_per_episode of each episode's windows, evenly spaced.
    std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ULL + static_cast<uint64_t>(iteration));
    std::uniform_int_distribution<size_t> pick(0, suite.scenarios.size() - 1);
    std::vector<RftState> states;
    std::vector<int64_t> state_in_job;
    double pdms_sum = 0.0;
    int episodes = 0;
    int64_t forks = 0;
    // --informative-states: every recorded tick of this rank's episodes, its id and whether its
    // group's rewards differ.
    std::vector<RftState> candidates;
    std::vector<int64_t> candidate_ids;
    std::vector<bool> candidate_informative;
    for (int e = 0; e < episodes_per_iteration; ++e) {
      const scenarios::ScenarioSpec& s = suite.scenarios[pick(rng)];
      if (e % where.world_size != where.rank) continue;
      std::vector<RftState> ticks;
      StateRecorder recorder(rig, layout, &ticks, labels);
      ReactiveGroups groups;
      groups.seed = o.seed;
      groups.iteration = iteration;
      groups.G = G;
      groups.T = T;
      groups.interval_s = cfg.traj_interval_s;
      groups.rule = rule;
      groups.exploration = exploration;
      groups.out = &states;
      for (int j = 0; j < o.states_per_episode; ++j) {
        groups.windows.push_back(SlotWindow(
            j, o.states_per_episode, harness::PlanningWindows(s.duration_s, s.planning_period_s)));
        groups.state_ids.push_back(static_cast<int64_t>(e) * o.states_per_episode + j);
      }
      LivePolicy live(net, rig, layout, o.reactive ? &groups : nullptr, o.plan_blend, o.plan_shape);
      std::vector<std::pair<torch::Tensor, torch::Tensor>> heads;  // per window: mean, log std
      if (o.informative_states) live.RecordHeads(&heads);
      std::vector<harness::PreviousPlan> previous_plans;  // --plan-blend: per window
      if (o.plan_blend > 0.0) live.RecordPreviousPlans(&previous_plans);
      harness::EpisodeOptions eo;
      eo.planning_period_s = s.planning_period_s;
      eo.keep_mosaic = false;
      if (!o.reactive) eo.observer = &recorder;
      const size_t before = states.size();
      const harness::EpisodeResult r = harness::RunEpisode(s, live, eo);
      if (!r.ok) throw std::runtime_error("wrft rft: episode " + s.name + " failed: " + r.error);
      if (o.reactive) {
        if (states.size() - before != static_cast<size_t>(o.states_per_episode)) {
          throw std::runtime_error("wrft rft: episode " + s.name + " planned fewer windows than " +
                                   "its duration gives");
        }
        forks += groups.forks;
      } else {
        if (ticks.empty())
          throw std::runtime_error("wrft rft: episode " + s.name + " has no window");
        if (o.plan_blend > 0.0) {
          if (previous_plans.size() != ticks.size())
            throw std::logic_error("wrft rft: episode " + s.name + " planned " +
                                   std::to_string(previous_plans.size()) +
                                   " windows and recorded " + std::to_string(ticks.size()));
          for (size_t k = 0; k < ticks.size(); ++k)
            ticks[k].previous = std::move(previous_plans[k]);
        }
        if (o.informative_states) {
          if (heads.size() != ticks.size())
            throw std::logic_error("wrft rft: episode " + s.name + " planned " +
                                   std::to_string(heads.size()) + " windows and recorded " +
                                   std::to_string(ticks.size()));
          for (size_t k = 0; k < ticks.size(); ++k) {
            const int64_t id = static_cast<int64_t>(e) * kTickStride + static_cast<int64_t>(k);
            const torch::Tensor group =
                DrawSamples(heads[k].first, heads[k].second, G, exploration,
                            StateNoiseSeed(o.seed, iteration, id));
            const std::vector<float> executed =
                SamplesAsExecuted(group.data_ptr<float>(), G, T, cfg.traj_interval_s,
                                  ticks[k].previous, o.plan_blend);
            const std::vector<float> r =
                NonReactiveRewards(executed.data(), G, T, ticks[k], reward_terms);
            candidate_informative.push_back(RewardsDiffer(r.data(), G, T));
            candidate_ids.push_back(id);
            candidates.push_back(std::move(ticks[k]));
          }
        } else {
          for (int j = 0; j < o.states_per_episode; ++j) {
            states.push_back(
                ticks[SlotWindow(j, o.states_per_episode, static_cast<int>(ticks.size()))]);
          }
        }
      }
      if (!o.informative_states) {
        for (int j = 0; j < o.states_per_episode; ++j)
          state_in_job.push_back(static_cast<int64_t>(e) * o.states_per_episode + j);
      }
      pdms_sum += r.mean_pdms;
      ++episodes;
    }
    double candidate_informative_share = 0.0;
    if (o.informative_states) {
      const std::vector<size_t> keep = PickInformativeStates(
          candidate_informative, static_cast<size_t>(o.states_per_iteration / where.world_size));
      for (size_t i : keep) {
        states.push_back(candidates[i]);
        state_in_job.push_back(candidate_ids[i]);
      }
      candidate_informative_share =
          static_cast<double>(std::count(candidate_informative.begin(),
                                         candidate_informative.end(), true)) /
          static_cast<double>(std::max<size_t>(1, candidate_informative.size()));
    }
    const auto t_update = std::chrono::steady_clock::now();
    const int64_t S = static_cast<int64_t>(states.size());
    const int64_t V = layout.num_views, H = layout.view_height_px, W = layout.view_width_px;
    torch::Tensor rgb = torch::empty({S, V, H, W, 3}, torch::kUInt8);
    torch::Tensor previous_rgb;  // the current views where a state has no previous tick
    if (cfg.previous_frame_input) previous_rgb = torch::empty({S, V, H, W, 3}, torch::kUInt8);
    std::vector<model::EgoStatusInput> egos;
    for (int64_t i = 0; i < S; ++i) {
      std::memcpy(rgb[i].data_ptr<uint8_t>(), states[i].rgb.data(), states[i].rgb.size());
      if (previous_rgb.defined()) {
        const std::vector<uint8_t>& p =
            states[i].previous_rgb.empty() ? states[i].rgb : states[i].previous_rgb;
        std::memcpy(previous_rgb[i].data_ptr<uint8_t>(), p.data(), p.size());
      }
      egos.push_back(states[i].ego);
    }
    // --expert-anchor: the expert's plans from the states, [S, T, 2] m.
    torch::Tensor expert_xy;
    if (expert) {
      expert_xy = torch::empty({S, T, 2});
      for (int64_t i = 0; i < S; ++i) {
        if (states[i].expert_xy.size() != static_cast<size_t>(T) * 2)
          throw std::logic_error("wrft rft: a recorded state has no expert plan");
        std::memcpy(expert_xy[i].data_ptr<float>(), states[i].expert_xy.data(),
                    states[i].expert_xy.size() * sizeof(float));
      }
    }
    auto as_images = [](const torch::Tensor& u8) {
      return u8.permute({0, 1, 4, 2, 3}).to(torch::kFloat).div_(255.0);
    };
    model::PlanInputs in;
    in.images = model::ModelImages(
        cfg, as_images(rgb), previous_rgb.defined() ? as_images(previous_rgb) : torch::Tensor());
    in.ego_status = model::EgoStatusTensor(egos);
    // With the encoder frozen, the policy and the reference (both --init's encoder; a resumed
    // run's is checked when it loads) plan from one encoding of the states, computed once.
    model::EncodedScene scene;
    if (!o.tune_encoder) {
      torch::NoGradGuard no_grad;
      scene = net->EncodeScene(in.images, /*semantic=*/false);
    }
    auto plan_of = [&](model::WorldRft& m) {
      return o.tune_encoder ? m->forward(in, model::kPlanOnly)
                            : m->PlanFromScene(scene, in.ego_status, model::kPlanOnly);
    };
    torch::Tensor mu_ref, heading_ref;
    {
      torch::NoGradGuard no_grad;
      const torch::Tensor traj_ref = plan_of(reference).traj;
      mu_ref = traj_ref.narrow(-1, 0, 2);  // [S, T, 2]
      heading_ref = traj_ref.select(-1, 2);  // [S, T], rad
    }
    // The first epoch's forward (with its graph) is also the sampling policy: detached, it gives
    // the groups' samples, their old log-probabilities and the mean plan, so no extra forward.
    const model::PlanOutputs first_pass = plan_of(net);
    // Where densities, ratios and the KL are taken: the plan's points, or its steps.
    auto space = [&](const torch::Tensor& points) {
      return o.step_noise ? model::StepsFromPoints(points) : points;
    };
    const torch::Tensor mean_plan = first_pass.traj.narrow(-1, 0, 2).detach().contiguous();
    // Sample groups from the current policy; the rewards from the futures (FCL).
    // sample_space, ref_space: the samples and the reference plan where densities are taken,
    // once (neither moves across the epochs).
    torch::Tensor samples, sample_space, old_log_prob, rewards = torch::zeros({S, G, T});
    // --exact-retime with --lateral-spread: where each sample's across marginal is centred.
    torch::Tensor retime_offsets;
    // The speed spread's direction per point: the sampling mean plan's (in the density's space),
    // for the old log-probabilities and every epoch's loss.
    const torch::Tensor spread_direction =
        space(model::PlanSpeedDirection(mean_plan, o.standing_forward_m));
    // --lateral-spread: the direction each point is shifted sideways along (unit-free).
    const torch::Tensor lateral_direction =
        model::PlanLateralDirection(mean_plan, o.standing_forward_m);
    // The sampling distribution's spreads (the options' speed and lateral spreads) along these
    // per-point directions, the across marginal centred at mu + centre_offset (undefined: mu).
    const auto spread_of = [&o](const torch::Tensor& speed_direction,
                                const torch::Tensor& across_direction,
                                const torch::Tensor& centre_offset) {
      model::PlanScaleSpread s{speed_direction, o.speed_spread, o.along_plan_ratio,
                               across_direction, o.lateral_spread};
      s.lateral_centre_offset = centre_offset;
      return s;
    };
    {
      torch::NoGradGuard no_grad;
      const torch::Tensor mu = mean_plan.unsqueeze(1).expand({S, G, T, 2});
      const torch::Tensor log_std =
          first_pass.traj_log_std.detach().unsqueeze(1).expand({S, G, T, 2});
      std::vector<torch::Tensor> offsets;  // per state, when DrawSamples gives one
      if (o.reactive) {
        // Drawn (with the same seeds) and rewarded in the episode, against their own forks.
        samples = torch::empty({S, G, T, 2});
        for (int64_t i = 0; i < S; ++i) {
          std::memcpy(samples[i].data_ptr<float>(), states[i].samples_xy.data(),
                      states[i].samples_xy.size() * sizeof(float));
          std::vector<float>& offset = states[i].retime_offset;
          if (!offset.empty())
            offsets.push_back(torch::from_blob(offset.data(), {G, T, 2}).clone());
        }
      } else {
        std::vector<torch::Tensor> groups;
        for (int64_t i = 0; i < S; ++i) {
          torch::Tensor offset;
          groups.push_back(
              DrawSamples(mean_plan[i], first_pass.traj_log_std[i].detach(), G, exploration,
                          StateNoiseSeed(o.seed, iteration, state_in_job[i]), &offset));
          if (offset.defined()) offsets.push_back(offset);
        }
        samples = torch::stack(groups);
      }
      if (!offsets.empty()) retime_offsets = torch::stack(offsets);
      sample_space = space(samples);
      old_log_prob = model::SampleLogProb(
          sample_space, space(mu), log_std,
          spread_of(spread_direction.unsqueeze(1).expand({S, G, T, 2}),
                    lateral_direction.unsqueeze(1).expand({S, G, T, 2}), retime_offsets));
    }
    const torch::Tensor ref_space = space(mu_ref);
    // The samples and the mean plan as the episode executes them: with --plan-blend, blended
    // across the plan executed before (once per state, for every reward term); else as drawn.
    std::vector<std::vector<float>> executed(S), executed_mean(S);
    for (int64_t i = 0; i < S; ++i) {
      executed[i] = SamplesAsExecuted(samples[i].data_ptr<float>(), G, T, cfg.traj_interval_s,
                                      states[i].previous, o.plan_blend);
      executed_mean[i] = SamplesAsExecuted(mean_plan[i].data_ptr<float>(), 1, T,
                                           cfg.traj_interval_s, states[i].previous, o.plan_blend);
    }
    int collided = 0, mean_collided = 0;
    double sample_pdms_sum = 0.0;  // --pdms-reward: the samples' PDMS, summed
    if (o.reactive) {
      for (int64_t i = 0; i < S; ++i) {
        mean_collided += states[i].mean_collided;
        std::memcpy(rewards[i].data_ptr<float>(), states[i].rewards.data(),
                    states[i].rewards.size() * sizeof(float));
        for (int g = 0; g < G; ++g) collided += states[i].rewards[g * T + T - 1] < 0;
      }
    } else {
      // The mean plan (what the policy executes) against the same futures.
      for (int64_t i = 0; i < S; ++i) {
        const std::vector<float> r = CollisionRewards(
            executed_mean[i].data(), 1, T, cfg.traj_interval_s, states[i].agents, {}, rule);
        mean_collided += r[T - 1] < 0;
      }
      for (int64_t i = 0; i < S; ++i) {
        // `collided` counts collisions alone (the log's column).
        const std::vector<float> r = NonReactiveRewards(executed[i].data(), G, T, states[i],
                                                        reward_terms, &collided, &sample_pdms_sum);
        std::memcpy(rewards[i].data_ptr<float>(), r.data(), r.size() * sizeof(float));
      }
    }
    if (o.progress_reward > 0.0) {
      for (int64_t i = 0; i < S; ++i) {
        AddProgressRewards(executed[i].data(), executed_mean[i].data(), G, T, o.progress_reward,
                           rewards[i].data_ptr<float>());
      }
    }
    // The groups with an advantage: some point where two samples' rewards differ.
    int informative = 0;
    for (int64_t i = 0; i < S; ++i) informative += RewardsDiffer(rewards[i].data_ptr<float>(), G, T);
    std::map<std::string, double> row;
    if (o.informative_states) {
      row["informative_share"] = static_cast<double>(informative) / S;
      row["candidate_informative_share"] = candidate_informative_share;
    }
    for (int epoch = 0; epoch < o.epochs; ++epoch) {
      const model::PlanOutputs po = epoch == 0 ? first_pass : plan_of(net);
      const torch::Tensor mu = po.traj.narrow(-1, 0, 2);
      torch::Tensor loss = torch::zeros({});
      // --reference-heading: the executed plan's headings (which no GRPO term reads) held to the
      // reference's, with the reference term's coefficient, rad^2.
      if (o.reference_heading) {
        loss = coef.reference * (po.traj.select(-1, 2) - heading_ref).pow(2).mean();
      }
      if (o.reference_across > 0.0) loss = loss + o.reference_across * model::AcrossPlanL2(mu, mu_ref);
      if (o.behind_start_penalty > 0.0)
        loss = loss + o.behind_start_penalty * model::BehindStartL2(mu);
      // --expert-anchor: the mean plan pulled towards the expert's plan from the same state
      // (m^2, mean over states and points), DAgger's imitation of the states the policy reaches.
      double expert_l2 = 0.0;
      if (expert_xy.defined()) {
        const torch::Tensor d2 = (mu - expert_xy).pow(2).sum(-1).mean();
        loss = loss + o.expert_anchor * d2;
        expert_l2 = d2.item<double>();
      }
      double kl = 0, entropy = 0, ref = 0, clip = 0;
      for (int64_t i = 0; i < S; ++i) {
        const torch::Tensor mu_g = mu[i].unsqueeze(0).expand({G, T, 2});
        const torch::Tensor ls_g = po.traj_log_std[i].unsqueeze(0).expand({G, T, 2});
        const model::PlanScaleSpread spread =
            spread_of(spread_direction[i].unsqueeze(0).expand({G, T, 2}),
                      lateral_direction[i].unsqueeze(0).expand({G, T, 2}),
                      retime_offsets.defined() ? retime_offsets[i] : torch::Tensor());
        const model::GrpoTerms t = model::GrpoLoss(sample_space[i], space(mu_g), ls_g,
                                                   ref_space[i].unsqueeze(0).expand({G, T, 2}),
                                                   old_log_prob[i], rewards[i], coef, spread);
        if (!std::isfinite(t.loss.item<double>())) {
          throw std::runtime_error(NonFiniteGroupMessage(t, rewards[i], old_log_prob[i],
                                                         sample_space[i], iteration, epoch, i,
                                                         o.out_path));
        }
        loss = loss + t.loss / static_cast<double>(S);
        kl += t.kl.item<double>();
        entropy += t.entropy.item<double>();
        ref += t.reference.item<double>();
        clip += t.clip_fraction.item<double>();
      }
      torch::Tensor loss_value = loss.detach().reshape({1}).to(torch::kDouble).clone();
      dp.Average(loss_value);  // all ranks agree on stopping
      if (!std::isfinite(loss_value.item<double>())) {
        throw std::runtime_error("wrft rft: non-finite GRPO loss at iteration " +
                                 std::to_string(iteration) + "; the last good checkpoint is " +
                                 o.out_path);
      }
      optimizer.zero_grad();
      loss.backward();
      dp.AverageGradients(params);
      // The gradient's norm before clipping: 0 when no group's rewards differ and the policy is
      // still the reference (every term of the objective is then flat).
      const double grad_norm = torch::nn::utils::clip_grad_norm_(params, o.grad_clip);
      optimizer.step();
      if (epoch == 0) {
        row["grad_norm"] = grad_norm;
        row["kl"] = kl / S;
        row["entropy"] = entropy / S;
        row["reference_l2"] = ref / S;
        row["mean_log_std"] = po.traj_log_std.mean().item<double>();
        if (expert_xy.defined()) row["expert_l2"] = expert_l2;
      }
      // The same states after epochs - 1 updates: how far the anchor pulls within an iteration
      // (the next iteration's states are other states).
      if (epoch == o.epochs - 1 && expert_xy.defined()) {
        row["expert_l2_last_epoch"] = expert_l2;
      }
      row["clip_fraction"] = clip / S;  // of the last epoch
    }
    const double update_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_update).count();
    ++iteration;
    row["mean_reward"] = rewards.mean().item<double>();
    // How far the groups explore: mean distance of a sample's last point from the mean plan's.
    row["last_point_spread_m"] = (samples.select(2, T - 1) - mean_plan.select(1, T - 1).unsqueeze(1))
                                     .norm(2, -1)
                                     .mean()
                                     .item<double>();
    row["sample_collision_rate"] = static_cast<double>(collided) / (S * G);
    if (o.pdms_reward > 0.0) row["sample_pdms"] = sample_pdms_sum / (S * G);
    row["mean_collision_rate"] = static_cast<double>(mean_collided) / S;
    row["episode_pdms"] = pdms_sum / episodes;
    row["groups_per_s"] = S / std::max(1e-9, update_s);
    dp.Average(row);  // the job's means (groups/s: the job's total)
    row["groups_per_s"] *= where.world_size;
    if (log) log->Add(iteration, row);
    out << "iteration " << iteration << "/" << o.iterations << "  reward " << std::fixed
        << std::setprecision(4) << row["mean_reward"] << "  collided samples "
        << row["sample_collision_rate"] << "  KL " << row["kl"] << "  entropy " << row["entropy"]
        << "  log_std " << row["mean_log_std"] << "  clip " << row["clip_fraction"]
        << "  episode PDMS " << row["episode_pdms"] << "  informative groups " << informative
        << "/" << S << "  " << std::setprecision(1) << row["groups_per_s"] << " groups/s";
    if (o.reactive) out << "  " << forks << " forks (rank 0)";
    out << "\n" << std::flush;
    if (iteration % o.checkpoint_every == 0 || iteration == o.iterations) {
      if (dp.is_root()) {
        model::SaveCheckpoint(o.out_path, net, &optimizer, iteration);
        log->Plot(stem + ".rft.png", "wrft rft " + fs::path(o.out_path).filename().string());
      } else if (o.rank_checkpoints) {
        model::SaveCheckpoint(stem + ".rank" + std::to_string(where.rank) + ".ckpt", net,
                              &optimizer, iteration);
      }
    }
  }
  out << "wrote " << o.out_path << "\n";
  return 0;
}

}  // namespace wrft::train
