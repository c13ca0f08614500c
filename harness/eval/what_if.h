// What-ifs at a planning window: how other plans would have scored, and what the agents would have
// done, had the policy given them instead (GRPO groups, search over candidates, the Python
// Env.fork). A closed-loop episode hands its forker to the policy with each observation; a what-if
// runs exactly the episode's own executing and scoring of a plan, and leaves the episode as it
// was, so forking never changes a score (tested).
#pragma once

#include <vector>

#include "core/trajectory.h"
#include "scoring/pdm_scorer.h"
#include "scoring/scene.h"
#include "scoring/sim_state.h"

namespace wrft::harness {

struct WhatIf {
  // The window's score of the plan, exactly what the episode records had the plan been given
  // (PDMS, and EPDMS with its extended comfort against the previous window when the run computes
  // it); states: the 41 simulated scoring states (from the window's ego status, steering rate 0).
  scoring::ProposalScore score;
  // The agents' futures the plan is scored against, world frame, 0.1 s steps from now: the log's
  // (non-reactive; the same for every plan) or a fork of SUMO with the ego on this plan (reactive).
  std::vector<scoring::AgentTrack> futures;
  // What the ego would execute over the next 4 s (LQR tracker and bicycle model from the
  // vehicle's current state), rear axle, world frame, 0.1 s steps from now.
  std::vector<scoring::SimState> executed;
};

class PlanForker {
 public:
  virtual ~PlanForker() = default;
  // One what-if per plan (ego frame at planning time). Invalid plans are what-ifs too: the ego
  // brakes and the score says why it is invalid, as in the episode.
  virtual std::vector<WhatIf> Fork(const std::vector<Trajectory>& plans_ego) = 0;
};

}  // namespace wrft::harness
