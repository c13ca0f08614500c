// Reads the loaded SUMO network through a SumoClient into core's Map (docs/scoring.md, "Map
// layers in wrft"): each edge's drivable lanes -> lanes of a road segment, internal junction lanes
// -> lane connectors, junction shapes -> intersections, sidewalks, cycle tracks and crossings ->
// walkways; rail, tram and water lanes are left out. Needs a loaded simulation. Lane polygons are the lane shape buffered by width / 2 (GEOS).
#pragma once

#include <string>
#include <vector>

#include "core/map.h"
#include "core/route.h"

namespace wrft::harness {

class SumoClient;

// Cached per network path for the life of the process; `sumo` has the network loaded.
const Map& ExtractSumoMap(const std::string& network_path, SumoClient& sumo);
// The map extracted earlier in this process for the network, nullptr if none was.
const Map* CachedSumoMap(const std::string& network_path);

// On-route lanes for the edges: every drivable lane of each edge and the internal lanes that join
// consecutive edges. Throws std::invalid_argument naming the first unknown edge or the first pair
// of edges with no connection.
Route BuildRoute(const Map& map, const std::vector<std::string>& edge_ids,
                 const std::string& source);

// NAVSIM's driving command from the route at the next junction after `current_edge`: the turn
// direction of the connection to the next route edge (straight at the end of the route).
DrivingCommand CommandAtNextJunction(const Route& route, const std::string& current_edge,
                                     SumoClient& sumo);

}  // namespace wrft::harness
