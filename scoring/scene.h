// What the scorer needs to score plans at one planning time: the map, the ego's route and state,
// and every agent's box over the scoring horizon at 10 Hz. It comes from the simulator, a scene
// file (docs/scene-format.md) or a user's logs; nothing in it knows of SUMO, GL or torch.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/agent_box.h"
#include "core/ego_state.h"
#include "core/map.h"
#include "core/route.h"

namespace wrft::scoring {

struct AgentSample {
  Pose2 X_W_center;           // box center pose in world
  Point2 velocity_world_mps;  // world frame
};

struct AgentTrack {
  std::string id;
  AgentClass cls = AgentClass::kCar;
  double length_m = 0.0;
  double width_m = 0.0;
  // steps[k] is the agent at k * agent_dt_s after planning time; nullopt where it is absent. The
  // agent exists between its first and last present sample.
  std::vector<std::optional<AgentSample>> steps;
};

struct ScoringScene {
  std::string token;
  Map map;
  Route route;  // on-route lanes in route.lane_ids
  EgoState ego;
  std::vector<AgentTrack> agents;               // vehicles, cyclists, pedestrians, static objects
  std::vector<std::string> red_light_lane_ids;  // lane connectors behind a red light now
  // Red lane connectors per 0.5 s frame from now (frame 0 = now), for EPDMS's traffic-light
  // compliance; empty: red_light_lane_ids held over the horizon.
  std::vector<std::vector<std::string>> red_light_lane_ids_per_frame;
  // The ego's recent past for EPDMS's history comfort, oldest first, ending with `ego` (NAVSIM:
  // the frames at -1.5, -1.0, -0.5 and 0 s). Fewer than 2 states: no history, HC = 1.
  std::vector<EgoState> ego_history;
  double agent_dt_s = 0.1;
};

}  // namespace wrft::scoring
