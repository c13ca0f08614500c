// Recording, slicing and forking agent futures.
#include "harness/sim/agent_futures.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "harness/sim/sumo_client.h"

namespace wrft::harness {

namespace {

// Tracks for the agents of snapshots[0], over all the given snapshots.
std::vector<scoring::AgentTrack> TracksOf(const std::vector<const std::vector<AgentBox>*>& steps) {
  std::vector<scoring::AgentTrack> tracks;
  std::map<std::string, size_t> index;
  for (const AgentBox& a : *steps.front()) {
    index[a.id] = tracks.size();
    scoring::AgentTrack t;
    t.id = a.id;
    t.cls = a.cls;
    t.length_m = a.length_m;
    t.width_m = a.width_m;
    t.steps.assign(steps.size(), std::nullopt);
    tracks.push_back(std::move(t));
  }
  for (size_t k = 0; k < steps.size(); ++k) {
    if (!steps[k]) continue;
    for (const AgentBox& a : *steps[k]) {
      auto it = index.find(a.id);
      if (it != index.end()) {
        tracks[it->second].steps[k] = scoring::AgentSample{a.X_W_center, a.velocity_world_mps};
      }
    }
  }
  return tracks;
}

}  // namespace

TrafficRecording RecordWorld(World& world, int steps,
                             const std::function<void(const World&)>& after_step) {
  TrafficRecording rec;
  for (int k = 0; k <= steps; ++k) {
    if (k > 0) {
      world.Step();
      if (after_step) after_step(world);
    }
    WorldSnapshot snap = world.Snapshot();
    rec.steps.push_back(std::move(snap.agents));
    rec.traffic_lights.push_back(std::move(snap.traffic_lights));
    rec.ego.push_back(snap.ego);
    rec.commands.push_back(snap.command);
    rec.ego_present.push_back(snap.ego_present ? 1 : 0);
  }
  return rec;
}

TrafficRecording RecordTraffic(const scenarios::ScenarioSpec& scenario, uint64_t seed,
                               double horizon_s) {
  WorldOptions options;
  options.ego_in_sumo = false;
  std::unique_ptr<World> world = World::Open(scenario, seed, options);
  TrafficRecording rec = RecordWorld(
      *world, static_cast<int>(std::lround((scenario.duration_s + horizon_s) / options.step_s)));
  rec.step_s = options.step_s;
  return rec;
}

TrafficRecording RecordLoggedDrive(const scenarios::ScenarioSpec& scenario, uint64_t seed,
                                   double horizon_s) {
  WorldOptions options;
  options.ego_in_sumo = true;
  options.ego_driven_by_sumo = true;
  std::unique_ptr<World> world = World::Open(scenario, seed, options);
  TrafficRecording rec = RecordWorld(
      *world, static_cast<int>(std::lround((scenario.duration_s + horizon_s) / options.step_s)));
  rec.step_s = options.step_s;
  return rec;
}

std::vector<scoring::AgentTrack> FuturesFromRecording(const TrafficRecording& recording, int step,
                                                      int horizon_steps) {
  std::vector<const std::vector<AgentBox>*> steps;
  for (int k = step; k <= step + horizon_steps; ++k) {
    steps.push_back(k >= 0 && k < static_cast<int>(recording.steps.size()) ? &recording.steps[k]
                                                                           : nullptr);
  }
  if (!steps.front()) return {};
  return TracksOf(steps);
}

namespace {

template <class T>
void Put(std::string* out, const T& v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
T Take(const std::string& in, size_t* at) {
  if (*at + sizeof(T) > in.size()) throw std::runtime_error("reactive fork: truncated result");
  T v;
  std::memcpy(&v, in.data() + *at, sizeof v);
  *at += sizeof v;
  return v;
}

// A length-prefixed string, and back.
void PutString(std::string* out, const std::string& s) {
  Put(out, static_cast<uint64_t>(s.size()));
  *out += s;
}

std::string TakeString(const std::string& in, size_t* at) {
  const uint64_t n = Take<uint64_t>(in, at);
  if (*at + n > in.size()) throw std::runtime_error("reactive fork: truncated result");
  std::string s = in.substr(*at, n);
  *at += n;
  return s;
}

// What a what-if records after each of its steps, as the child process sends it to its parent.
struct WhatIfLog {
  std::vector<std::vector<AgentBox>> agents;
  std::vector<std::vector<TrafficLightLink>> traffic_lights;
};

std::string Serialize(const WhatIfLog& log) {
  std::string out;
  Put(&out, static_cast<uint64_t>(log.agents.size()));
  for (const std::vector<AgentBox>& agents : log.agents) {
    Put(&out, static_cast<uint64_t>(agents.size()));
    for (const AgentBox& a : agents) {
      PutString(&out, a.id);
      Put(&out, static_cast<int32_t>(a.cls));
      for (double v : {a.length_m, a.width_m, a.height_m, a.X_W_center.x, a.X_W_center.y,
                       a.X_W_center.yaw_rad, a.velocity_world_mps.x, a.velocity_world_mps.y}) {
        Put(&out, v);
      }
    }
  }
  Put(&out, static_cast<uint64_t>(log.traffic_lights.size()));
  for (const std::vector<TrafficLightLink>& links : log.traffic_lights) {
    Put(&out, static_cast<uint64_t>(links.size()));
    for (const TrafficLightLink& l : links) {
      PutString(&out, l.connector_lane_id);
      Put(&out, l.state);
    }
  }
  return out;
}

WhatIfLog Deserialize(const std::string& in) {
  size_t at = 0;
  WhatIfLog log;
  log.agents.resize(Take<uint64_t>(in, &at));
  for (std::vector<AgentBox>& agents : log.agents) {
    agents.resize(Take<uint64_t>(in, &at));
    for (AgentBox& a : agents) {
      a.id = TakeString(in, &at);
      a.cls = static_cast<AgentClass>(Take<int32_t>(in, &at));
      for (double* v : {&a.length_m, &a.width_m, &a.height_m, &a.X_W_center.x, &a.X_W_center.y,
                        &a.X_W_center.yaw_rad, &a.velocity_world_mps.x, &a.velocity_world_mps.y}) {
        *v = Take<double>(in, &at);
      }
    }
  }
  log.traffic_lights.resize(Take<uint64_t>(in, &at));
  for (std::vector<TrafficLightLink>& links : log.traffic_lights) {
    links.resize(Take<uint64_t>(in, &at));
    for (TrafficLightLink& l : links) {
      l.connector_lane_id = TakeString(in, &at);
      l.state = Take<char>(in, &at);
    }
  }
  return log;
}

// The what-if steps on the World, recording the agents after each.
void SimulateWhatIf(World& world, const std::function<Pose2(double)>& ego_pose_at,
                    const std::function<double(double)>& ego_speed_at, int horizon_steps,
                    WhatIfLog* log) {
  const double step_s = 0.1;
  for (int k = 1; k <= horizon_steps; ++k) {
    world.ApplyEgo(ego_pose_at(k * step_s), ego_speed_at(k * step_s));
    world.Step();
    WorldSnapshot snap = world.Snapshot();
    log->agents.push_back(std::move(snap.agents));
    log->traffic_lights.push_back(std::move(snap.traffic_lights));
  }
}

// The what-if in a child process: fork() copies this process, libsumo's simulation included, so
// the child continues from exactly this state while the parent's World is never touched (cost:
// the horizon, not Restore's replay of everything since the start). The child only steps SUMO,
// writes the agents to a pipe and leaves with _exit (no destructors, no atexit handlers, no GL
// or torch calls). nullopt when the process cannot fork or the child fails.
std::optional<WhatIfLog> WhatIfInChildProcess(
    World& world, const std::function<Pose2(double)>& ego_pose_at,
    const std::function<double(double)>& ego_speed_at, int horizon_steps) {
  int fds[2];
  if (::pipe(fds) != 0) return std::nullopt;
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    ::close(fds[0]);
    int status = 1;
    try {
      WhatIfLog log;
      SimulateWhatIf(world, ego_pose_at, ego_speed_at, horizon_steps, &log);
      const std::string bytes = Serialize(log);
      size_t written = 0;
      while (written < bytes.size()) {
        const ssize_t n = ::write(fds[1], bytes.data() + written, bytes.size() - written);
        if (n <= 0) break;
        written += static_cast<size_t>(n);
      }
      status = written == bytes.size() ? 0 : 1;
    } catch (...) {
    }
    ::_exit(status);
  }
  ::close(fds[1]);
  std::string bytes;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n > 0) {
      bytes.append(buffer, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return Deserialize(bytes);
}

}  // namespace

std::vector<scoring::AgentTrack> ReactiveFutures(World& world,
                                                 const std::function<Pose2(double)>& ego_pose_at,
                                                 const std::function<double(double)>& ego_speed_at,
                                                 int horizon_steps, ForkMethod method,
                                                 ForkMethod* method_used,
                                                 std::vector<std::vector<TrafficLightLink>>* traffic_lights) {
  const WorldSnapshot now = world.Snapshot();
  WhatIfLog log;
  log.agents.push_back(now.agents);
  log.traffic_lights.push_back(now.traffic_lights);
  const bool log_incidents = world.log_sumo_incidents();
  world.set_log_sumo_incidents(false);  // a what-if: its incidents are not the episode's
  std::optional<WhatIfLog> child;
  if (method == ForkMethod::kProcess && world.sumo().Name() == "libsumo") {
    child = WhatIfInChildProcess(world, ego_pose_at, ego_speed_at, horizon_steps);
  }
  if (method_used) *method_used = child ? ForkMethod::kProcess : ForkMethod::kReplay;
  if (child) {
    log.agents.insert(log.agents.end(), child->agents.begin(), child->agents.end());
    log.traffic_lights.insert(log.traffic_lights.end(), child->traffic_lights.begin(),
                              child->traffic_lights.end());
  } else {
    // Over libtraci (the simulation is another process) or when fork() is not possible.
    const auto saved = world.Save();
    SimulateWhatIf(world, ego_pose_at, ego_speed_at, horizon_steps, &log);
    world.Restore(saved);
  }
  world.set_log_sumo_incidents(log_incidents);
  if (traffic_lights) *traffic_lights = std::move(log.traffic_lights);
  std::vector<const std::vector<AgentBox>*> steps;
  for (const auto& s : log.agents) steps.push_back(&s);
  return TracksOf(steps);
}

}  // namespace wrft::harness
