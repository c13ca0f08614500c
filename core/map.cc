// Map lookups and polyline helpers; and the small name tables of route.h.
#include "core/map.h"

#include <cmath>

#include "core/route.h"

namespace wrft {

void Map::IndexLanes() {
  lane_index_.clear();
  for (size_t i = 0; i < lanes.size(); ++i) lane_index_[lanes[i].id] = i;
}

const Lane* Map::FindLane(const std::string& id) const {
  auto it = lane_index_.find(id);
  return it == lane_index_.end() ? nullptr : &lanes[it->second];
}

double PolylineLength(const std::vector<Point2>& polyline) {
  double length_m = 0.0;
  for (size_t i = 1; i < polyline.size(); ++i) {
    length_m += std::hypot(polyline[i].x - polyline[i - 1].x, polyline[i].y - polyline[i - 1].y);
  }
  return length_m;
}

const char* DrivingCommandName(DrivingCommand command) {
  switch (command) {
    case DrivingCommand::kLeft:
      return "left";
    case DrivingCommand::kStraight:
      return "straight";
    case DrivingCommand::kRight:
      return "right";
    case DrivingCommand::kUnknown:
      break;
  }
  return "unknown";
}

}  // namespace wrft
