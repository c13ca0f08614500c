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

// Road surface: every lane a vehicle of some class may use (buses, taxis, bicycles included, as
// nuPlan's roadblocks hold every lane); sidewalks are the lanes that allow pedestrians only.
bool IsRoadSurface(SumoClient& sumo, const std::string& lane_id) {
  const std::vector<std::string> allowed = sumo.LaneAllowed(lane_id);
  return allowed.empty() ||
         std::any_of(allowed.begin(), allowed.end(), [](const std::string& c) { return c != "pedestrian"; });
}

// The junction of an internal edge ":<junction>_<index>".
std::string JunctionOfInternalEdge(const std::string& edge_id) {
  const size_t us = edge_id.rfind('_');
  return edge_id.substr(1, us == std::string::npos ? std::string::npos : us - 1);
}

Map Extract(const std::string& network_path, SumoClient& sumo) {
  Map map;
  std::map<std::string, size_t> segment_of_edge;
  for (const std::string& lane_id : sumo.LaneIds()) {
    std::vector<Point2> centerline = sumo.LaneShape(lane_id);
    const double width = sumo.LaneWidth(lane_id);
    if (!IsRoadSurface(sumo, lane_id)) {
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
    for (const SumoLaneLink& link : sumo.LaneLinks(lane_id)) {
      const std::string next =
          link.approached_internal.empty() ? link.approached_lane : link.approached_internal;
      if (IsRoadSurface(sumo, next)) lane.successor_ids.push_back(next);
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
