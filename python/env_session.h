// A closed-loop episode driven from outside, one planning window per Step(): what wrft.Env wraps.
// The episode itself is harness::RunEpisode, unchanged, on the simulation thread; its policy is
// a channel that hands each observation out and waits for the plan. So an Env episode scores
// exactly as `wrft run` does with the same plans.
#pragma once

#include <condition_variable>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "harness/eval/episode.h"
#include "harness/eval/what_if.h"
#include "render/rig.h"
#include "scenarios/scenario.h"

namespace wrft::python {

// An observation that owns what it points at.
struct OwnedObservation {
  harness::Observation observation;  // frames / scene point into the members below
  render::Frames frames;
  scoring::ScoringScene scene;
};

struct EnvSensors {
  bool images = true;  // render the rig's views (and depth, semantics) every window
  render::RigSpec rig;
  bool privileged = false;  // the scoring scene in the observation
};

struct EnvStep {
  std::shared_ptr<const OwnedObservation> observation;  // the next window's (null when none)
  bool has_score = false;       // false for Reset()
  scoring::ProposalScore score;  // the stepped plan's window score (states cleared)
  bool done = false;            // the episode ended (time limit or error)
  std::optional<harness::EpisodeResult> result;  // when done
};

class EnvSession {
 public:
  EnvSession(EnvSensors sensors, harness::EpisodeOptions options);
  ~EnvSession();  // abandons a running episode
  EnvSession(const EnvSession&) = delete;
  EnvSession& operator=(const EnvSession&) = delete;

  // Starts `scenario` (abandoning a running episode) and waits for its first observation.
  EnvStep Reset(const scenarios::ScenarioSpec& scenario);
  // Gives the current window's plan (ego frame) and waits for the next observation or the end.
  // Throws std::logic_error when no episode is running.
  EnvStep Step(const Trajectory& plan_ego);
  // What-ifs of `plans_ego` at the current window (harness/eval/what_if.h): each scored exactly
  // as Step() would score it, the episode left as it was. Throws std::logic_error when no episode
  // is running.
  std::vector<harness::WhatIf> Fork(const std::vector<Trajectory>& plans_ego);
  bool running() const;

 private:
  class Channel;
  void Abandon();
  EnvStep WaitForNext(bool expect_score);

  EnvSensors sensors_;
  harness::EpisodeOptions options_;
  std::shared_ptr<Channel> channel_;
  std::future<void> episode_done_;
};

}  // namespace wrft::python
