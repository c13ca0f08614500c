// Scenario and suite descriptions (value types, no SUMO): what network, which traffic, where the
// ego starts and goes, for how long, with which seed and evaluation mode. Loaded from YAML by
// scenario_loader.h; run by harness/world.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wrft::scenarios {

// nuPlan's names; every report says which was used.
enum class EvalMode { kOpenLoop, kClosedLoopNonReactive, kClosedLoopReactive };
const char* EvalModeName(EvalMode mode);
// "open-loop", "closed-loop-nonreactive", "closed-loop-reactive"; throws naming the choices.
EvalMode EvalModeFromString(const std::string& name);

struct FlowSpec {
  std::string from_edge;
  std::string to_edge;
  double vehicles_per_hour = 600.0;
  double begin_s = 0.0;
  double end_s = 3600.0;
  std::string vehicle_type = "car";  // car, truck, bus, bicycle
  std::string depart_lane = "best";  // SUMO departLane
  std::string depart_speed = "max";  // SUMO departSpeed
};

struct PedestrianFlowSpec {
  std::string from_edge;
  std::string to_edge;
  double persons_per_hour = 300.0;
  double begin_s = 0.0;
  double end_s = 3600.0;
};

struct EgoSpec {
  std::vector<std::string> route_edges;  // SUMO edge ids, in order
  int start_lane_index = 0;              // on the first route edge
  double start_position_m = 0.0;         // along that lane
  double start_speed_mps = 0.0;
};

// A scripted event. stopped_vehicle: a vehicle parked at (lane, position_m) from time_s.
// cut_in: at time_s the nearest vehicle ahead in an adjacent lane within 30 m is made to change
// into the ego's lane. red_light: at time_s the traffic light `tls` shows red for `duration_s`.
// pedestrian_crossing: at time_s a pedestrian walks from `from_edge` to `to_edge` (across a
// crossing), stepping out in front of traffic.
struct EventSpec {
  std::string type;  // stopped_vehicle, cut_in, red_light, pedestrian_crossing
  double time_s = 0.0;
  std::string lane;
  double position_m = 0.0;
  double duration_s = 1e9;
  std::string tls;
  std::string from_edge;
  std::string to_edge;
};

struct ScenarioSpec {
  std::string name;
  std::string source;                    // the file it came from, for messages
  std::string family;                    // empty unless expanded from a family
  int family_index = -1;                 // its instance index in the family (seed_base + index)
  std::string network_path;              // resolved path of the .net.xml
  std::vector<std::string> route_files;  // extra SUMO route files (resolved paths)
  std::vector<FlowSpec> flows;
  std::vector<PedestrianFlowSpec> pedestrian_flows;
  double warmup_s = 0.0;  // traffic runs this long before the ego appears
  EgoSpec ego;
  std::vector<EventSpec> events;
  double duration_s = 20.0;
  double planning_period_s = 0.5;
  uint64_t seed = 0;
  EvalMode mode = EvalMode::kClosedLoopNonReactive;
  std::vector<std::string> tags;
};

struct SuiteSpec {
  std::string name;
  std::string source;
  std::vector<ScenarioSpec> scenarios;
};

}  // namespace wrft::scenarios
