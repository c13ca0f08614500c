// PDM-Closed's centerline: from the on-route lane under the ego, the cheapest chain of on-route
// lanes (by length) reaching as far along the route as 30 road segments, joined end to end.
#pragma once

#include <string>
#include <vector>

#include "core/map.h"
#include "core/route.h"
#include "scoring/map_index.h"
#include "scoring/path.h"
#include "scoring/vehicle_params.h"

namespace wrft::scoring {

struct Centerline {
  Path path;
  std::vector<std::string> lane_ids;  // in driving order
  double speed_limit_mps = 0.0;       // of the starting lane (NaN if unknown)
};

// From the ego's rear-axle pose X_W_rear_axle. `index` must be BuildMapIndex(map, route).
// Throws std::invalid_argument when the route has no lane in the map.
Centerline FindCenterline(const Map& map, const Route& route, const Pose2& X_W_rear_axle,
                          const MapIndex& index, const VehicleParams& vehicle,
                          int search_depth = 30);

}  // namespace wrft::scoring
