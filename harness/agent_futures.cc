// Recording, slicing and forking agent futures.
#include "harness/agent_futures.h"

#include <cmath>
#include <map>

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

TrafficRecording RecordTraffic(const scenarios::ScenarioSpec& scenario, uint64_t seed,
                               double horizon_s) {
  WorldOptions options;
  options.ego_in_sumo = false;
  std::unique_ptr<World> world = World::Open(scenario, seed, options);
  TrafficRecording rec;
  rec.step_s = options.step_s;
  const int steps = static_cast<int>(std::lround((scenario.duration_s + horizon_s) / rec.step_s));
  for (int k = 0; k <= steps; ++k) {
    if (k > 0) world->Step();
    WorldSnapshot snap = world->Snapshot();
    rec.steps.push_back(std::move(snap.agents));
    rec.traffic_lights.push_back(std::move(snap.traffic_lights));
  }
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

std::vector<scoring::AgentTrack> ReactiveFutures(World& world,
                                                 const std::function<Pose2(double)>& ego_pose_at,
                                                 const std::function<double(double)>& ego_speed_at,
                                                 int horizon_steps) {
  const auto saved = world.Save();
  const bool log = world.log_sumo_incidents();
  world.set_log_sumo_incidents(false);  // a what-if: its incidents are not the episode's
  const double step_s = 0.1;
  std::vector<std::vector<AgentBox>> snaps{world.Snapshot().agents};
  for (int k = 1; k <= horizon_steps; ++k) {
    world.ApplyEgo(ego_pose_at(k * step_s), ego_speed_at(k * step_s));
    world.Step();
    snaps.push_back(world.Snapshot().agents);
  }
  world.Restore(saved);
  world.set_log_sumo_incidents(log);
  std::vector<const std::vector<AgentBox>*> steps;
  for (const auto& s : snaps) steps.push_back(&s);
  return TracksOf(steps);
}

}  // namespace wrft::harness
