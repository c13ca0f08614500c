// Map value types in the world frame, the layers NAVSIM's scorer reads (see docs/scoring.md,
// "Map layers in wrft"): lanes and lane connectors with centerlines and polygons, road segments,
// intersections and car parks. Filled from a SUMO network by scenarios/, or from a scene file.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "core/pose2.h"

namespace wrft {

// A simple polygon: one outer ring, counter-clockwise or clockwise, not closed (last != first).
struct Polygon2 {
  std::vector<Point2> ring;
};

struct Lane {
  std::string id;                  // SUMO lane id, e.g. "e0_1"; internal lanes start with ':'
  std::string road_segment_id;     // SUMO edge id (for connectors: the junction's internal edge)
  bool is_connector = false;       // SUMO internal junction lane
  std::vector<Point2> centerline;  // world, m, in driving direction
  double width_m = 3.2;
  double speed_limit_mps = 13.89;
  Polygon2 polygon;  // centerline buffered by width / 2
  std::vector<std::string> successor_ids;
  std::vector<std::string> predecessor_ids;
};

struct RoadSegment {
  std::string id;  // SUMO edge id
  std::vector<std::string> lane_ids;
  Polygon2 polygon;  // union of its lanes
};

struct Intersection {
  std::string id;  // SUMO junction id
  Polygon2 polygon;
};

struct CarPark {
  std::string id;
  Polygon2 polygon;
};

struct Map {
  std::vector<Lane> lanes;  // lanes and lane connectors
  std::vector<RoadSegment> road_segments;
  std::vector<Intersection> intersections;
  std::vector<CarPark> car_parks;
  // Not drivable, not scored; for the renderer: sidewalks and walking areas (raised by a curb)
  // and pedestrian crossings (at road level).
  std::vector<Polygon2> walkways;
  std::vector<Polygon2> crossings;

  // Rebuilds the id -> index table; call after filling lanes.
  void IndexLanes();
  // nullptr when unknown. Needs IndexLanes() after the last change to `lanes`.
  const Lane* FindLane(const std::string& id) const;

 private:
  std::unordered_map<std::string, size_t> lane_index_;
};

// Length of a polyline in m.
double PolylineLength(const std::vector<Point2>& polyline);

}  // namespace wrft
