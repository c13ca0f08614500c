// The simulated world: SUMO (embedded through libsumo) drives the traffic; wrft drives the ego,
// a SUMO vehicle of vType "ego" that other traffic reacts to, whose pose wrft sets every step.
// libsumo is a process-wide singleton, so there is at most one embedded World per process
// (opening a second one is an error); parallel work uses processes. The same World can instead
// drive a `sumo` or `sumo-gui` process over TraCI (libtraci; WorldOptions::sumo_binary), which is
// how `--sumo-gui` shows a run; at most one such World is open at a time too.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/agent_box.h"
#include "core/ego_state.h"
#include "core/map.h"
#include "core/route.h"
#include "scenarios/scenario.h"

namespace wrft::harness {

class SumoClient;

struct WorldOptions {
  double step_s = 0.1;
  // false: the ego is not inserted into SUMO, so traffic cannot react to it (recordings for the
  // non-reactive mode). wrft still tracks the ego's state.
  bool ego_in_sumo = true;
  // true: SUMO drives the ego (its own car-following and lane changes, the "human" reference
  // row); ApplyEgo is ignored and snapshots report SUMO's ego.
  bool ego_driven_by_sumo = false;
  // One stderr line per SUMO teleport or collision (they are counted either way).
  bool log_sumo_incidents = true;
  // "": SUMO embedded through libsumo (the default). Otherwise the SUMO program ("sumo",
  // "sumo-gui" or a path) that Open starts and drives through libtraci, with sumo_extra_args added
  // to its command line. The simulation is the same either way (tested bit for bit).
  std::string sumo_binary;
  std::vector<std::string> sumo_extra_args;
  // Remote only: when this World closes, its SUMO process keeps running and the next remote World
  // with the same program and arguments reloads it (one sumo-gui window across a suite) instead of
  // starting another. CloseParkedRemoteSumoClient() (sumo_client.h) ends it; so does exit.
  bool keep_sumo_process = false;
};

struct TrafficLightLink {
  std::string connector_lane_id;  // internal lane the link leads through
  char state = 'G';               // SUMO state letter: r, y, g, G, o, ...
};

struct WorldSnapshot {
  double time_s = 0.0;  // since the ego appeared
  EgoState ego;
  std::vector<AgentBox> agents;  // vehicles and pedestrians, ego excluded
  std::vector<TrafficLightLink> traffic_lights;
  DrivingCommand command = DrivingCommand::kStraight;
  std::string ego_edge_id;  // SUMO's edge for the ego ("" when not in SUMO)
  // false once SUMO's own ego (ego_driven_by_sumo) has left the network at its route's end; the
  // ego is then its last state, stopped.
  bool ego_present = true;
};

// SUMO's --lanechange.duration in every World: a lane change takes this long (s), moving sideways
// continuously, instead of SUMO's default jump of a lane width in one step.
inline constexpr double kLaneChangeDurationS = 3.0;

struct WorldCounters {
  int teleports = 0;
  int sumo_collisions = 0;
};

class World {
 public:
  // Loads the scenario's network and traffic with `seed`, runs the warm-up, inserts the ego at
  // its start. Throws std::runtime_error naming the scenario file and the field for bad input
  // (unknown edge, unconnected route, start beyond the lane, network SUMO cannot read).
  static std::unique_ptr<World> Open(const scenarios::ScenarioSpec& scenario, uint64_t seed,
                                     const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Advances SUMO one step (step_s) and runs the scenario's events due by then.
  void Step();
  double TimeS() const;
  WorldSnapshot Snapshot() const;
  // The snapshot's ego alone (cheap: no traffic queries).
  EgoState Ego() const;
  // Puts the ego (rear-axle pose in world, speed along its heading) where wrft says it is.
  void ApplyEgo(const Pose2& X_W_rear_axle, double speed_mps, double accel_mps2 = 0.0);

  struct SavedState;
  // Save is cheap (a step count); Restore rebuilds the exact state by reloading the scenario and
  // replaying wrft's recorded ego inputs (cost: the steps since the start, warm-up included).
  std::shared_ptr<const SavedState> Save();
  void Restore(const std::shared_ptr<const SavedState>& state);

  // Where SUMO has the ego's front bumper (its vehicle position) and heading; nullopt before it is
  // inserted or when not in SUMO. SUMO's heading on a lane is the chord from its back to its
  // front, so on a curve it differs from wrft's rear-axle yaw; the front is placed exactly.
  std::optional<Pose2> SumoEgoFront() const;
  // Whether the ego is a vehicle in SUMO now (inserted, and WorldOptions::ego_in_sumo).
  bool EgoIsSumoVehicle() const;

  // wrft's ego at every Step() since the start (what Restore replays).
  const std::vector<EgoState>& ego_inputs() const;
  // The SUMO this World drives (for drawing in sumo-gui, and tests).
  SumoClient& sumo() const;

  const Map& map() const;
  const Route& route() const;
  const scenarios::ScenarioSpec& scenario() const;
  WorldCounters counters() const;
  // Whether Step() prints SUMO's incidents (WorldOptions::log_sumo_incidents); forks turn it off
  // for their what-if steps. Restore's replay never prints them again.
  void set_log_sumo_incidents(bool log);
  bool log_sumo_incidents() const;
  // WorldOptions::keep_sumo_process, e.g. off once the SUMO process is known to be gone.
  void set_keep_sumo_process(bool keep);

 private:
  struct Impl;
  explicit World(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wrft::harness
