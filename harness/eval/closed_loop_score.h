// Episode-level results of a closed-loop run: collisions counted as events (one per agent per
// contact, classified at first contact with NAVSIM's at-fault rules) and nuPlan's closed-loop
// score per episode (CLS-NR in non-reactive mode, CLS-R in reactive mode), as nuplan-devkit's
// closed_loop_*_weighted_average aggregation defines it. docs/scoring.md, "Episode scores".
#pragma once

#include <string>
#include <vector>

#include "core/agent_box.h"
#include "core/map.h"
#include "scoring/map_index.h"
#include "scoring/path.h"
#include "scoring/sim_state.h"
#include "scoring/vehicle_params.h"

namespace wrft::harness {

// What an episode executed, at dt_s: the ego's states and the agents around it at each step.
struct EpisodeTrace {
  double dt_s = 0.1;
  std::vector<scoring::SimState> ego;         // rear axle, world frame
  std::vector<std::vector<AgentBox>> agents;  // [step] present agents
  // The logged drive of the same scenario (the expert nuPlan compares progress with), rear axle.
  std::vector<Pose2> expert;
};

enum class CollisionTarget { kVehicle, kVru, kStatic };  // VRU: pedestrians and bicycles

struct CollisionEvent {
  int step = 0;  // first contact
  std::string agent_id;
  CollisionTarget target = CollisionTarget::kVehicle;
  bool at_fault = false;
  std::string kind;  // stopped_ego, stopped_track, rear, front, lateral
};

// One event per agent per contact (a contact ends when the boxes separate), classified at its
// first step: stopped ego (<= 0.05 m/s) not at fault; a static or stopped agent at fault; an agent
// behind (> 150 deg from the heading) not at fault; the front bumper touching it at fault;
// otherwise lateral, at fault when the ego straddles lanes or leaves the drivable area.
std::vector<CollisionEvent> FindCollisionEvents(const EpisodeTrace& trace, const Map& map,
                                                const scoring::MapIndex& index,
                                                const scoring::VehicleParams& vehicle);

struct ClosedLoopScore {
  // Multipliers.
  double no_at_fault_collisions = 1.0;  // prod over vehicle, VRU, static of max(0, 1 - n/(t+1))
  double drivable_area_compliance = 1.0;  // 0 when a corner is > 0.3 m outside the drivable area
  double making_progress = 1.0;           // 0 when progress along the route < 0.2 x the expert's
  double driving_direction_compliance = 1.0;  // oncoming metres in 1 s: < 2 -> 1, < 6 -> 0.5
  // Weighted 5, 5, 4, 2.
  double progress_along_route = 1.0;  // min(1, max(ego, 2) / max(expert, 2)), 0 below -2 m
  double ttc_within_bound = 1.0;      // 0 when any step projects a hit within 0.95 s
  double speed_limit_compliance = 1.0;
  double comfortable = 1.0;  // nuPlan's six comfort checks on the executed states
  double score = 1.0;        // product of multipliers x weighted mean
  double ego_progress_m = 0.0, expert_progress_m = 0.0;
};

ClosedLoopScore ScoreClosedLoop(const EpisodeTrace& trace, const std::vector<CollisionEvent>& events,
                                const Map& map, const scoring::MapIndex& index,
                                const scoring::Path& route, const scoring::VehicleParams& vehicle);

}  // namespace wrft::harness
