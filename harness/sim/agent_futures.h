// Agent futures for scoring a plan, in both closed-loop modes (DESIGN.md, "The closed loop"):
// non-reactive futures come from a recording of the same scenario and seed in which the ego does
// not influence traffic; reactive futures from a fork of the live World with the ego on its plan.
#pragma once

#include <functional>
#include <vector>

#include "harness/sim/world.h"
#include "scoring/scene.h"

namespace wrft::harness {

struct TrafficRecording {
  double step_s = 0.1;
  std::vector<std::vector<AgentBox>> steps;  // [k] -> agents at k * step_s after the ego appeared
  std::vector<std::vector<TrafficLightLink>> traffic_lights;  // [k]
  std::vector<EgoState> ego;                                  // [k] the World's ego
  std::vector<DrivingCommand> commands;                       // [k]
  std::vector<char> ego_present;  // [k] 0 once SUMO's own ego has left at its route's end
};

// steps + 1 snapshots of an open World (now, then after each Step), calling after_step(world)
// after every step.
TrafficRecording RecordWorld(World& world, int steps,
                             const std::function<void(const World&)>& after_step = {});

// The log of the non-reactive mode, as nuPlan and NAVSIM record theirs: SUMO drives the ego
// (the sumo-expert "human") for duration_s + horizon_s and the traffic reacts to it. Its agents
// exclude the ego. Opens (and closes) the process's World.
TrafficRecording RecordLoggedDrive(const scenarios::ScenarioSpec& scenario, uint64_t seed,
                                   double horizon_s = 5.0);

// Runs the scenario with the ego absent from SUMO for duration_s + horizon_s and records every
// step. Opens (and closes) the process's World: call it when no World is open.
TrafficRecording RecordTraffic(const scenarios::ScenarioSpec& scenario, uint64_t seed,
                               double horizon_s = 5.0);

// Tracks of the agents present at `step`, over steps .. step + horizon_steps (absent where an
// agent is not in the recording at a step, or past its end).
std::vector<scoring::AgentTrack> FuturesFromRecording(const TrafficRecording& recording, int step,
                                                      int horizon_steps = 50);

// How a fork simulates its what-if. kProcess: in a child process (fork(), an exact copy of the
// embedded simulation; costs the horizon only); falls back to kReplay for a World over libtraci
// or when the process cannot fork. kReplay: Save(), the steps, Restore() (reload and replay of
// every step since the start). Both give the same futures, bit for bit (tested).
enum class ForkMethod { kProcess, kReplay };

// Forks the World: horizon_steps steps with the ego at ego_pose_at(t) (t after now, s) and speed
// ego_speed_at(t), recording the agents present now. The World is left as it was. method_used, when
// given, says which method ran; traffic_lights, when given, receives the signals of steps
// 0 .. horizon_steps of the fork (now first).
std::vector<scoring::AgentTrack> ReactiveFutures(World& world,
                                                 const std::function<Pose2(double)>& ego_pose_at,
                                                 const std::function<double(double)>& ego_speed_at,
                                                 int horizon_steps = 50,
                                                 ForkMethod method = ForkMethod::kProcess,
                                                 ForkMethod* method_used = nullptr,
                                                 std::vector<std::vector<TrafficLightLink>>* traffic_lights = nullptr);

}  // namespace wrft::harness
