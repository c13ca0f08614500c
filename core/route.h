// The ego's route: SUMO edges in driving order and the on-route lanes (edge lanes and the internal
// junction lanes joining them), plus the NAVSIM driving command derived from it.
#pragma once

#include <string>
#include <vector>

namespace wrft {

enum class DrivingCommand { kLeft, kStraight, kRight, kUnknown };

const char* DrivingCommandName(DrivingCommand command);

struct Route {
  std::vector<std::string> edge_ids;  // in driving order
  std::vector<std::string> lane_ids;  // on-route lanes, in driving order
};

}  // namespace wrft
