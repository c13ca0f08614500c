// The channel between the stepping caller and RunEpisode on the simulation thread.
#include "python/env_session.h"

#include <stdexcept>

#include "harness/eval/what_if.h"
#include "python/sim_thread.h"

namespace wrft::python {

// Shared by the caller and the episode: observation out, plan in, score out, end.
class EnvSession::Channel final : public harness::Policy, public harness::EpisodeObserver {
 public:
  explicit Channel(const EnvSensors& sensors) : sensors_(sensors) {}

  // Policy (simulation thread).
  std::string Name() const override { return "python-env"; }
  bool NeedsImages() const override { return sensors_.images; }
  bool Privileged() const override { return sensors_.privileged; }
  const render::RigSpec* Rig() const override { return sensors_.images ? &sensors_.rig : nullptr; }
  harness::PolicyPlan Plan(const harness::Observation& o) override {
    auto owned = std::make_shared<OwnedObservation>();
    owned->observation = o;
    if (o.frames) {
      owned->frames = *o.frames;
      owned->observation.frames = &owned->frames;
    }
    if (o.scene) {
      owned->scene = *o.scene;
      owned->observation.scene = &owned->scene;
    }
    owned->observation.scorer_config = nullptr;
    owned->observation.forker = nullptr;
    std::unique_lock<std::mutex> lock(mutex_);
    observation_ = std::move(owned);
    plan_.reset();
    state_changed_.notify_all();
    for (;;) {
      state_changed_.wait(lock, [this] {
        return plan_.has_value() || abandoned_ || fork_request_.has_value();
      });
      if (abandoned_) throw std::runtime_error("the Env episode was abandoned (reset or closed)");
      if (plan_) break;
      // A what-if asked for by the caller: run here, on the simulation thread, at this window.
      std::vector<Trajectory> plans = std::move(*fork_request_);
      fork_request_.reset();
      lock.unlock();
      ForkReply reply;
      try {
        if (!o.forker) throw std::logic_error("this episode offers no what-ifs");
        reply.what_ifs = o.forker->Fork(plans);
      } catch (const std::exception& e) {
        reply.error = e.what();
      }
      lock.lock();
      fork_reply_ = std::move(reply);
      state_changed_.notify_all();
    }
    harness::PolicyPlan plan;
    plan.traj_ego = std::move(*plan_);
    plan_.reset();
    return plan;
  }

  // Observer (simulation thread): the stepped plan's score.
  void OnTick(const harness::TickView& tick) override {
    std::lock_guard<std::mutex> lock(mutex_);
    score_ = *tick.score;
    score_->states.clear();
  }

  void Finish(harness::EpisodeResult result) {
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(result);
    state_changed_.notify_all();
  }

  // Caller side.
  void GivePlan(Trajectory plan) {
    std::lock_guard<std::mutex> lock(mutex_);
    observation_.reset();
    score_.reset();
    plan_ = std::move(plan);
    state_changed_.notify_all();
  }
  void Abandon() {
    std::lock_guard<std::mutex> lock(mutex_);
    abandoned_ = true;
    state_changed_.notify_all();
  }
  // What-ifs at the window the episode waits in (its observation is out, no plan given yet).
  std::vector<harness::WhatIf> Fork(std::vector<Trajectory> plans) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!observation_ || result_) {
      throw std::logic_error("Env.fork(): no window is waiting for a plan; call reset() first");
    }
    fork_reply_.reset();
    fork_request_ = std::move(plans);
    state_changed_.notify_all();
    state_changed_.wait(lock, [this] { return fork_reply_.has_value() || result_.has_value(); });
    if (!fork_reply_) throw std::runtime_error("Env.fork(): the episode ended during the fork");
    ForkReply reply = std::move(*fork_reply_);
    fork_reply_.reset();
    if (!reply.error.empty()) throw std::runtime_error("Env.fork(): " + reply.error);
    return std::move(reply.what_ifs);
  }
  EnvStep Wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    state_changed_.wait(lock, [this] { return observation_ != nullptr || result_.has_value(); });
    EnvStep step;
    step.observation = observation_;
    if (score_) {
      step.has_score = true;
      step.score = *score_;
    }
    if (result_) {
      step.done = true;
      step.result = *result_;
      step.observation = nullptr;
    }
    return step;
  }
  bool finished() {
    std::lock_guard<std::mutex> lock(mutex_);
    return result_.has_value();
  }

 private:
  EnvSensors sensors_;
  std::mutex mutex_;
  std::condition_variable state_changed_;
  std::shared_ptr<OwnedObservation> observation_;
  std::optional<Trajectory> plan_;
  std::optional<scoring::ProposalScore> score_;
  std::optional<harness::EpisodeResult> result_;
  bool abandoned_ = false;
  struct ForkReply {
    std::vector<harness::WhatIf> what_ifs;
    std::string error;
  };
  std::optional<std::vector<Trajectory>> fork_request_;
  std::optional<ForkReply> fork_reply_;
};

EnvSession::EnvSession(EnvSensors sensors, harness::EpisodeOptions options)
    : sensors_(std::move(sensors)), options_(std::move(options)) {}

EnvSession::~EnvSession() { Abandon(); }

bool EnvSession::running() const { return channel_ != nullptr && !channel_->finished(); }

void EnvSession::Abandon() {
  if (!channel_) return;
  channel_->Abandon();
  if (episode_done_.valid()) episode_done_.wait();
  channel_.reset();
}

EnvStep EnvSession::Reset(const scenarios::ScenarioSpec& scenario) {
  Abandon();
  if (scenario.mode == scenarios::EvalMode::kOpenLoop) {
    throw std::invalid_argument(scenario.source + ": " + scenario.name +
                                ": an Env steps closed-loop modes only (this scenario is open-loop)");
  }
  channel_ = std::make_shared<Channel>(sensors_);
  std::shared_ptr<Channel> channel = channel_;
  harness::EpisodeOptions options = options_;
  options.planning_period_s = scenario.planning_period_s;
  options.keep_mosaic = false;
  episode_done_ = RunOnSimThread([channel, scenario, options]() mutable {
    options.observer = channel.get();
    harness::EpisodeResult result = harness::RunEpisode(scenario, *channel, options);
    channel->Finish(std::move(result));
  });
  return channel_->Wait();
}

std::vector<harness::WhatIf> EnvSession::Fork(const std::vector<Trajectory>& plans_ego) {
  if (!channel_ || channel_->finished())
    throw std::logic_error("Env.fork(): no episode is running; call reset() first");
  return channel_->Fork(plans_ego);
}

EnvStep EnvSession::Step(const Trajectory& plan_ego) {
  if (!channel_ || channel_->finished())
    throw std::logic_error("Env.step(): no episode is running; call reset() first");
  channel_->GivePlan(plan_ego);
  EnvStep step = channel_->Wait();
  if (step.done) {
    episode_done_.wait();
  }
  return step;
}

}  // namespace wrft::python
