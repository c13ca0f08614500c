// SUMO's network queries -> Map (lanes, road segments, intersections, sidewalks); route lanes by
// following lane links.
#include "harness/sim/sumo_map.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "harness/sim/sumo_client.h"
#include "scoring/map_polygons.h"

namespace wrft::harness {

namespace {

bool IsInternal(const std::string& id) { return !id.empty() && id[0] == ':'; }

// SUMO's vehicle classes that do not drive on roads, or do not drive (rail, water, air, feet);
// with bicycles and scooters, which ride on roads only where a road's edge has their lane.
bool IsRoadVehicleClass(const std::string& c) {
  static const std::set<std::string> kNotRoad = {
      "pedestrian", "wheelchair", "bicycle",       "scooter",   "tram",
      "rail_urban", "rail",       "rail_electric", "rail_fast", "subway",
      "cable_car",  "ship",       "aircraft",      "drone",     "container"};
  return kNotRoad.count(c) == 0;
}

// What a lane is to the map layer (docs/scoring.md, "Map layers in wrft"):
// - road surface: a lane some road vehicle may use (cars, buses, taxis, delivery, motorcycles),
//   or a bicycle lane of an edge that has such a lane (nuPlan's roadblocks hold every lane of a
//   road);
// - path: the other lanes for pedestrians or cyclists (sidewalks, footways, cycle tracks,
//   crossings), drawn as walkways, never drivable;
// - neither: rail, tram, water (OpenStreetMap's railways and waterways), left out of the map.
enum class LaneUse { kRoad, kPath, kNone };

struct LaneClasses {
  std::map<std::string, LaneUse> use_of_lane;
  std::set<std::string> edges_with_road_lanes;
};

LaneClasses ClassifyLanes(SumoClient& sumo, const std::vector<std::string>& lane_ids) {
  LaneClasses out;
  std::map<std::string, std::vector<std::string>> allowed_of_lane;
  for (const std::string& id : lane_ids) {
    std::vector<std::string> allowed = sumo.LaneAllowed(id);
    if (allowed.empty() || std::any_of(allowed.begin(), allowed.end(), IsRoadVehicleClass)) {
      out.edges_with_road_lanes.insert(sumo.LaneEdge(id));
      out.use_of_lane[id] = LaneUse::kRoad;
    }
    allowed_of_lane[id] = std::move(allowed);
  }
  for (const std::string& id : lane_ids) {
    if (out.use_of_lane.count(id)) continue;
    const std::vector<std::string>& a = allowed_of_lane[id];
    const auto allows = [&](const char* c) { return std::find(a.begin(), a.end(), c) != a.end(); };
    const bool bike = allows("bicycle") || allows("scooter");
    const bool walk = allows("pedestrian") || allows("wheelchair");
    // A bicycle lane of a road's own edge is road; a shared foot and cycle lane beside it is a
    // path (a pavement cyclists may use), as is every other foot or cycle lane and connector.
    if (bike && !walk && !IsInternal(id) && out.edges_with_road_lanes.count(sumo.LaneEdge(id))) {
      out.use_of_lane[id] = LaneUse::kRoad;
    } else if (walk || bike) {
      out.use_of_lane[id] = LaneUse::kPath;
    } else {
      out.use_of_lane[id] = LaneUse::kNone;
    }
  }
  return out;
}

// The junction of an internal edge ":<junction>_<index>".
std::string JunctionOfInternalEdge(const std::string& edge_id) {
  const size_t us = edge_id.rfind('_');
  return edge_id.substr(1, us == std::string::npos ? std::string::npos : us - 1);
}

Map Extract(const std::string& network_path, SumoClient& sumo) {
  Map map;
  std::map<std::string, size_t> segment_of_edge;
  const std::vector<std::string> lane_ids = sumo.LaneIds();
  const LaneClasses classes = ClassifyLanes(sumo, lane_ids);
  const auto use_of = [&](const std::string& id) {
    auto it = classes.use_of_lane.find(id);
    return it == classes.use_of_lane.end() ? LaneUse::kNone : it->second;
  };
  // Junctions that some lane connector passes through, and those a road or path enters or leaves
  // or crosses: a junction of railways or waterways alone is no intersection (a level crossing
  // is one, and so is the junction a road ends in even where only a tram line goes on).
  std::set<std::string> junctions_with_connectors, junctions_kept;
  for (const std::string& lane_id : lane_ids) {
    const LaneUse use = use_of(lane_id);
    const bool internal = IsInternal(lane_id);
    // Links are read once: for the junction a lane leads into, and a road lane's successors.
    const std::vector<SumoLaneLink> links =
        internal && use != LaneUse::kRoad ? std::vector<SumoLaneLink>{} : sumo.LaneLinks(lane_id);
    if (internal) {
      const std::string junction = JunctionOfInternalEdge(sumo.LaneEdge(lane_id));
      junctions_with_connectors.insert(junction);
      if (use != LaneUse::kNone) junctions_kept.insert(junction);
    } else {
      for (const SumoLaneLink& link : links) {
        if (link.approached_internal.empty() || !classes.use_of_lane.count(link.approached_lane)) {
          continue;
        }
        if (use != LaneUse::kNone || use_of(link.approached_lane) != LaneUse::kNone) {
          junctions_kept.insert(JunctionOfInternalEdge(sumo.LaneEdge(link.approached_internal)));
        }
      }
    }
    if (use == LaneUse::kNone) continue;
    std::vector<Point2> centerline = sumo.LaneShape(lane_id);
    const double width = sumo.LaneWidth(lane_id);
    if (use == LaneUse::kPath) {
      Lane walk;
      walk.centerline = centerline;
      walk.width_m = width;
      Map tmp;
      tmp.lanes.push_back(walk);
      tmp.lanes[0].id = lane_id;
      scoring::CompleteMapPolygons(tmp, network_path);
      if (tmp.lanes.empty()) continue;  // degenerate (skipped with a warning)
      // SUMO names crossing lanes ":<junction>_c<k>_0", walking areas ":<junction>_w<k>_0".
      const bool crossing = IsInternal(lane_id) && lane_id.find("_c") != std::string::npos &&
                            lane_id.find("_w") == std::string::npos;
      (crossing ? map.crossings : map.walkways).push_back(tmp.lanes[0].polygon);
      continue;
    }
    Lane lane;
    lane.id = lane_id;
    lane.road_segment_id = sumo.LaneEdge(lane_id);
    lane.is_connector = IsInternal(lane_id);
    lane.centerline = std::move(centerline);
    lane.width_m = width;
    lane.speed_limit_mps = sumo.LaneMaxSpeed(lane_id);
    for (const SumoLaneLink& link : links) {
      const std::string next =
          link.approached_internal.empty() ? link.approached_lane : link.approached_internal;
      if (use_of(next) == LaneUse::kRoad) lane.successor_ids.push_back(next);
    }
    if (!lane.is_connector) {
      auto it = segment_of_edge.find(lane.road_segment_id);
      if (it == segment_of_edge.end()) {
        it = segment_of_edge.emplace(lane.road_segment_id, map.road_segments.size()).first;
        map.road_segments.push_back({lane.road_segment_id, {}, {}});
      }
      map.road_segments[it->second].lane_ids.push_back(lane.id);
    }
    map.lanes.push_back(std::move(lane));
  }
  std::map<std::string, size_t> index_of;
  for (size_t i = 0; i < map.lanes.size(); ++i) index_of[map.lanes[i].id] = i;
  for (size_t i = 0; i < map.lanes.size(); ++i) {
    for (const std::string& next : map.lanes[i].successor_ids) {
      auto n = index_of.find(next);
      if (n != index_of.end()) map.lanes[n->second].predecessor_ids.push_back(map.lanes[i].id);
    }
  }
  scoring::CompleteMapPolygons(map, network_path);
  // Intersections: the junction's shape united with the polygons of its internal lanes (SUMO's
  // junction shapes often leave parts of their connectors out; nuPlan's never do).
  std::map<std::string, std::vector<std::vector<Point2>>> rings_of_junction;
  for (const std::string& junction_id : sumo.JunctionIds()) {
    if (IsInternal(junction_id)) continue;
    if (junctions_with_connectors.count(junction_id) && !junctions_kept.count(junction_id)) {
      continue;
    }
    std::vector<Point2> ring = sumo.JunctionShape(junction_id);
    if (ring.size() > 3 && ring.front().x == ring.back().x && ring.front().y == ring.back().y) {
      ring.pop_back();
    }
    // A dead end's shape has no area; its turnaround lanes may still make one.
    if (ring.size() >= 3 && std::abs(scoring::RingArea(ring)) >= 1e-6) {
      rings_of_junction[junction_id].push_back(std::move(ring));
    }
  }
  for (const Lane& lane : map.lanes) {
    if (lane.is_connector) {
      rings_of_junction[JunctionOfInternalEdge(lane.road_segment_id)].push_back(lane.polygon.ring);
    }
  }
  for (const auto& [junction_id, rings] : rings_of_junction) {
    for (std::vector<Point2>& piece : scoring::UnionRings(rings)) {
      map.intersections.push_back({junction_id, {std::move(piece)}});
    }
  }
  // Each lane polygon is its own centerline's buffer, so segments that share an edge (the two
  // directions of a curved road) miss each other by millimetres there.
  scoring::CloseDrivableSeams(map);
  return map;
}

std::map<std::string, Map>& MapCache() {
  static std::map<std::string, Map> cache;
  return cache;
}

}  // namespace

const Map& ExtractSumoMap(const std::string& network_path, SumoClient& sumo) {
  auto it = MapCache().find(network_path);
  if (it == MapCache().end()) {
    it = MapCache().emplace(network_path, Extract(network_path, sumo)).first;
  }
  return it->second;
}

const Map* CachedSumoMap(const std::string& network_path) {
  auto it = MapCache().find(network_path);
  return it == MapCache().end() ? nullptr : &it->second;
}

Route BuildRoute(const Map& map, const std::vector<std::string>& edge_ids,
                 const std::string& source) {
  std::map<std::string, std::vector<const Lane*>> lanes_of_edge;
  for (const Lane& lane : map.lanes) {
    if (!lane.is_connector) lanes_of_edge[lane.road_segment_id].push_back(&lane);
  }
  Route route;
  route.edge_ids = edge_ids;
  std::set<std::string> added;
  auto add = [&](const std::string& id) {
    if (added.insert(id).second) route.lane_ids.push_back(id);
  };
  for (size_t i = 0; i < edge_ids.size(); ++i) {
    auto it = lanes_of_edge.find(edge_ids[i]);
    if (it == lanes_of_edge.end()) {
      throw std::invalid_argument(source + ": ego.route[" + std::to_string(i) +
                                  "]: unknown edge '" + edge_ids[i] +
                                  "' (not a drivable edge of the network)");
    }
    for (const Lane* lane : it->second) add(lane->id);
    if (i + 1 == edge_ids.size()) break;
    // Internal lanes from this edge to the next one: follow connectors until the next edge.
    bool connected = false;
    for (const Lane* lane : it->second) {
      for (const std::string& succ : lane->successor_ids) {
        std::vector<std::string> chain;
        const Lane* cur = map.FindLane(succ);
        while (cur && cur->is_connector && chain.size() < 8) {
          chain.push_back(cur->id);
          cur = cur->successor_ids.empty() ? nullptr : map.FindLane(cur->successor_ids.front());
        }
        if (cur && cur->road_segment_id == edge_ids[i + 1]) {
          connected = true;
          for (const std::string& c : chain) add(c);
        }
      }
    }
    if (!connected) {
      throw std::invalid_argument(source + ": ego.route: no connection from edge '" + edge_ids[i] +
                                  "' to edge '" + edge_ids[i + 1] + "'");
    }
  }
  return route;
}

DrivingCommand CommandAtNextJunction(const Route& route, const std::string& current_edge,
                                     SumoClient& sumo) {
  auto it = std::find(route.edge_ids.begin(), route.edge_ids.end(), current_edge);
  if (it == route.edge_ids.end()) {
    // On an internal edge: the command of the turn being made, from the edge before it.
    return DrivingCommand::kUnknown;
  }
  if (it + 1 == route.edge_ids.end()) return DrivingCommand::kStraight;
  const std::string& next = *(it + 1);
  for (int lane = 0; lane < sumo.EdgeLaneCount(current_edge); ++lane) {
    const std::string lane_id = current_edge + "_" + std::to_string(lane);
    for (const SumoLaneLink& link : sumo.LaneLinks(lane_id)) {
      if (sumo.LaneEdge(link.approached_lane) != next) continue;
      const std::string& d = link.direction;
      if (d == "l" || d == "L" || d == "t") return DrivingCommand::kLeft;
      if (d == "r" || d == "R") return DrivingCommand::kRight;
      return DrivingCommand::kStraight;
    }
  }
  return DrivingCommand::kStraight;
}

}  // namespace wrft::harness
