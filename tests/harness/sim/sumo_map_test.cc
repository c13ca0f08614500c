// The map layer on networks the way OpenStreetMap conversions make them, each built here with
// netconvert from plain XML: a zero-length connector, a four-lane edge, bus / bicycle / sidewalk
// lanes, and a roundabout whose junction shapes leave parts of their entries out.
#include "harness/sim/sumo_map.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>

#include "harness/sim/agent_futures.h"
#include "harness/sim/sumo_client.h"
#include "harness/sim/world.h"
#include "scoring/map_index.h"
#include "scoring/map_polygons.h"

namespace wrft::harness {
namespace {

namespace fs = std::filesystem;

// A folder of this test process's own, removed at the end.
class NetDir {
 public:
  NetDir() : dir_(fs::temp_directory_path() / ("wrft_map_test_" + std::to_string(getpid()))) {
    fs::create_directories(dir_);
  }
  ~NetDir() { fs::remove_all(dir_); }
  // Writes the plain-XML nodes / edges and runs netconvert; returns the .net.xml path.
  std::string Build(const std::string& name, const std::string& nodes, const std::string& edges,
                    const std::string& options = "") const {
    const fs::path nod = dir_ / (name + ".nod.xml"), edg = dir_ / (name + ".edg.xml"),
                   net = dir_ / (name + ".net.xml");
    std::ofstream(nod) << "<nodes>" << nodes << "</nodes>\n";
    std::ofstream(edg) << "<edges>" << edges << "</edges>\n";
    const std::string cmd = "netconvert --no-warnings -n " + nod.string() + " -e " + edg.string() +
                            " " + options + " -o " + net.string() + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return net.string();
  }

 private:
  fs::path dir_;
};

scenarios::ScenarioSpec On(const std::string& net, std::vector<std::string> route) {
  scenarios::ScenarioSpec s;
  s.name = "map_test";
  s.source = "map_test";
  s.network_path = net;
  s.ego.route_edges = std::move(route);
  s.ego.start_position_m = 10.0;
  s.ego.start_speed_mps = 5.0;
  return s;
}

// The point `lateral_m` left of a lane's centerline, halfway along it.
Point2 AlongLane(const Lane& lane, double lateral_m = 0.0) {
  const Point2& a = lane.centerline.front();
  const Point2& b = lane.centerline.back();
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  return {0.5 * (a.x + b.x) - (b.y - a.y) / len * lateral_m,
          0.5 * (a.y + b.y) + (b.x - a.x) / len * lateral_m};
}

const Lane& LaneById(const Map& map, const std::string& id) {
  const Lane* lane = map.FindLane(id);
  if (!lane) throw std::runtime_error("no lane " + id);
  return *lane;
}

TEST(SumoMap, ZeroLengthConnectorIsSkippedWithAWarningAndTheRouteStillJoins) {
  const NetDir dir;
  // Two edges meeting straight at a priority node: netconvert gives the connector ':B_0_0' two
  // identical shape points.
  const std::string net =
      dir.Build("zero",
                R"(<node id="A" x="0" y="0"/><node id="B" x="100" y="0" type="priority"/>
         <node id="C" x="200" y="0"/>)",
                R"(<edge id="AB" from="A" to="B" numLanes="1" speed="13.89"/>
         <edge id="BC" from="B" to="C" numLanes="1" speed="13.89"/>)",
                "--no-turnarounds");
  testing::internal::CaptureStderr();
  std::unique_ptr<World> world = World::Open(On(net, {"AB", "BC"}), 1);
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("lane ':B_0_0' has fewer than two distinct shape points"), std::string::npos)
      << log;
  const Map& map = world->map();
  EXPECT_EQ(map.FindLane(":B_0_0"), nullptr);
  // AB_0 now leads straight to BC_0, and the route holds both edges' lanes.
  EXPECT_EQ(LaneById(map, "AB_0").successor_ids, std::vector<std::string>{"BC_0"});
  const std::vector<std::string>& route = world->route().lane_ids;
  EXPECT_NE(std::find(route.begin(), route.end(), "BC_0"), route.end());
}

TEST(SumoMap, EveryLaneOfAFourLaneEdgeIsDrivable) {
  const NetDir dir;
  // Default 3.2 m lanes (their sides meet only up to rounding) and a diagonal edge whose
  // coordinates are written to 10 decimals.
  const std::string net = dir.Build("four",
                                    R"(<node id="A" x="0" y="0"/><node id="B" x="100" y="0"/>
         <node id="C" x="0" y="50"/><node id="D" x="86.6025403784" y="100"/>)",
                                    R"(<edge id="W4" from="A" to="B" numLanes="4" speed="13.89"/>
         <edge id="D4" from="C" to="D" numLanes="4" speed="13.89"/>)",
                                    "--precision 10");
  for (const char* edge : {"W4", "D4"}) {
    SCOPED_TRACE(edge);
    std::unique_ptr<World> world = World::Open(On(net, {edge}), 1);
    const Map& map = world->map();
    const scoring::MapIndex index = scoring::BuildMapIndex(map, world->route());
    int pieces = 0;
    for (const RoadSegment& seg : map.road_segments) pieces += seg.id == edge;
    EXPECT_EQ(pieces, 1);  // the four lanes merge into one road polygon
    for (int i = 0; i < 4; ++i) {
      const Lane& lane = LaneById(map, std::string(edge) + "_" + std::to_string(i));
      for (double lateral : {-1.5, 0.0, 1.5}) {
        EXPECT_TRUE(index.drivable.AnyContains(AlongLane(lane, lateral)))
            << lane.id << " at " << lateral << " m";
      }
    }
  }
}

TEST(SumoMap, BusAndBicycleLanesAreRoadAndPedestrianLanesAreSidewalk) {
  const NetDir dir;
  const std::string net = dir.Build(
      "bus",
      R"(<node id="A" x="0" y="0"/><node id="B" x="100" y="0"/><node id="C" x="200" y="0"/>)",
      R"(<edge id="AB" from="A" to="B" numLanes="3" speed="13.89">
           <lane index="0" allow="pedestrian" width="2.0"/><lane index="1" allow="bus"/></edge>
         <edge id="BC" from="B" to="C" numLanes="3" speed="13.89">
           <lane index="0" allow="pedestrian" width="2.0"/>
           <lane index="1" allow="bicycle" width="1.5"/></edge>)",
      "--no-turnarounds");
  scenarios::ScenarioSpec s = On(net, {"AB", "BC"});
  s.ego.start_lane_index = 2;  // the one lane for cars
  std::unique_ptr<World> world = World::Open(s, 1);
  const Map& map = world->map();
  const scoring::MapIndex index = scoring::BuildMapIndex(map, world->route());
  for (const char* id : {"AB_1", "BC_1", "AB_2", "BC_2"}) {
    SCOPED_TRACE(id);
    ASSERT_NE(map.FindLane(id), nullptr);
    EXPECT_TRUE(index.drivable.AnyContains(AlongLane(LaneById(map, id))));
  }
  for (const char* id : {"AB_0", "BC_0"}) EXPECT_EQ(map.FindLane(id), nullptr) << id;
  EXPECT_EQ(map.walkways.size(), 2u);
  // The middle of the 2 m sidewalk right of the bus lane is not drivable.
  EXPECT_FALSE(index.drivable.AnyContains(AlongLane(LaneById(map, "AB_1"), -(0.5 * 3.2 + 1.0))));
}

// The area of junction `id`'s shape in a .net.xml (0 when it has none), read from the file.
double JunctionShapeArea(const std::string& net, const std::string& id) {
  std::ifstream in(net);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("<junction id=\"" + id + "\"");
  if (at == std::string::npos) return 0.0;
  const size_t shape = text.find("shape=\"", at);
  if (shape == std::string::npos || shape > text.find('>', at)) return 0.0;
  std::istringstream points(text.substr(shape + 7, text.find('"', shape + 7) - shape - 7));
  std::vector<Point2> ring;
  std::string xy;
  while (points >> xy) ring.push_back({std::stod(xy), std::stod(xy.substr(xy.find(',') + 1))});
  return std::abs(scoring::RingArea(ring));
}

// OpenStreetMap's railways, tram lines and cycle tracks become SUMO edges beside the road; none of
// them is road surface. A bicycle lane of the road's own edge still is (the test above). Built
// without netconvert's normalisation, so that the coordinates below are the ones written here.
TEST(SumoMap, RailwaysTramLinesAndCycleTracksAreNotDrivable) {
  const NetDir dir;
  const std::string net = dir.Build(
      "rail",
      R"(<node id="A" x="0" y="0"/><node id="B" x="100" y="0"/><node id="C" x="200" y="-8"/>
         <node id="D" x="0" y="20"/><node id="E" x="100" y="20"/><node id="F" x="200" y="45"/>
         <node id="G" x="0" y="-15"/><node id="H" x="200" y="-15"/>
         <node id="J" x="0" y="-30"/><node id="K" x="200" y="-30"/>
         <node id="L" x="0" y="60"/><node id="M" x="200" y="60"/>
         <node id="P" x="0" y="90"/><node id="Q" x="100" y="90"/><node id="R" x="200" y="110"/>)",
      R"(<edge id="AB" from="A" to="B" numLanes="1" speed="13.89"/>
         <edge id="BC" from="B" to="C" numLanes="1" speed="13.89"/>
         <edge id="DE" from="D" to="E" numLanes="1" speed="30" allow="rail"/>
         <edge id="EF" from="E" to="F" numLanes="1" speed="30" allow="rail"/>
         <edge id="GH" from="G" to="H" numLanes="1" speed="5" allow="bicycle" width="2.5"/>
         <edge id="JK" from="J" to="K" numLanes="1" speed="5" allow="pedestrian bicycle" width="3"/>
         <edge id="LM" from="L" to="M" numLanes="1" speed="14" allow="tram"/>
         <edge id="PQ" from="P" to="Q" numLanes="1" speed="14" allow="passenger tram"/>
         <edge id="QR" from="Q" to="R" numLanes="1" speed="14" allow="tram"/>)",
      "--no-turnarounds --offset.disable-normalization");
  std::unique_ptr<World> world = World::Open(On(net, {"AB", "BC"}), 1);
  const Map& map = world->map();
  const scoring::MapIndex index = scoring::BuildMapIndex(map, world->route());
  for (const char* id : {"AB_0", "BC_0", "PQ_0"}) {
    ASSERT_NE(map.FindLane(id), nullptr) << id;
    EXPECT_TRUE(index.drivable.AnyContains(AlongLane(LaneById(map, id)))) << id;
  }
  for (const char* id : {"DE_0", "EF_0", "GH_0", "JK_0", "LM_0", "QR_0"}) {
    EXPECT_EQ(map.FindLane(id), nullptr) << id;
  }
  // On each track's centreline (rail, rail after the bend, cycle track, shared path, tram, the
  // tram line the street turns into): not drivable.
  for (const Point2 p : {Point2{50, 20}, Point2{150, 32.5}, Point2{100, -15}, Point2{100, -30},
                         Point2{100, 60}, Point2{150, 100}}) {
    EXPECT_FALSE(index.drivable.AnyContains(p)) << p.x << ", " << p.y;
  }
  // E joins two rail edges only (its shape has an area, so the old rule made it an intersection):
  // none there. Q ends the street, though only the tram goes on: it stays, as does B.
  ASSERT_GT(JunctionShapeArea(net, "E"), 1.0);
  const auto has = [&](const char* id) {
    return std::any_of(map.intersections.begin(), map.intersections.end(),
                       [&](const Intersection& i) { return i.id == id; });
  };
  EXPECT_FALSE(has("E"));
  EXPECT_TRUE(has("Q"));
  EXPECT_TRUE(has("B"));
  // The cycle track and the shared path are drawn as paths; the rails and the trams are not drawn.
  EXPECT_EQ(map.walkways.size(), 2u);
}

// A shared foot and cycle lane on a road's edge is a path; a bicycle lane there is road.
TEST(SumoMap, SharedFootAndCycleLaneBesideTheRoadIsAPath) {
  const NetDir dir;
  const std::string net =
      dir.Build("shared", R"(<node id="A" x="0" y="0"/><node id="B" x="100" y="0"/>)",
                R"(<edge id="AB" from="A" to="B" numLanes="3" speed="13.89">
           <lane index="0" allow="pedestrian bicycle" width="2.5"/>
           <lane index="1" allow="bicycle" width="1.5"/></edge>)",
                "--offset.disable-normalization");
  scenarios::ScenarioSpec s = On(net, {"AB"});
  s.ego.start_lane_index = 2;
  std::unique_ptr<World> world = World::Open(s, 1);
  const Map& map = world->map();
  const scoring::MapIndex index = scoring::BuildMapIndex(map, world->route());
  EXPECT_EQ(map.FindLane("AB_0"), nullptr);
  ASSERT_NE(map.FindLane("AB_1"), nullptr);
  EXPECT_EQ(map.walkways.size(), 1u);
  EXPECT_TRUE(index.drivable.AnyContains(AlongLane(LaneById(map, "AB_1"))));
}

TEST(SumoMap, RoundaboutConnectorsLieInsideTheirIntersection) {
  const NetDir dir;
  // Radius 10 m, two-lane ring and arms; with rectangular lane cuts the entries' internal lanes
  // end up to 2.6 m outside their junction's shape.
  std::ostringstream nodes, edges;
  const char* arm[4] = {"E", "N", "W", "S"};
  for (int i = 0; i < 4; ++i) {
    const double a = i * kPi / 2;
    nodes << "<node id=\"r" << arm[i] << "\" x=\"" << 10 * std::cos(a) << "\" y=\""
          << 10 * std::sin(a) << "\" type=\"priority\"/><node id=\"o" << arm[i] << "\" x=\""
          << 80 * std::cos(a) << "\" y=\"" << 80 * std::sin(a) << "\"/>";
    const char* next = arm[(i + 1) % 4];
    edges << "<edge id=\"ring_" << arm[i] << next << "\" from=\"r" << arm[i] << "\" to=\"r" << next
          << "\" numLanes=\"2\" speed=\"8.33\" shape=\"";
    for (int k = 0; k <= 5; ++k) {
      const double b = a + k * kPi / 10;
      edges << (k ? " " : "") << 10 * std::cos(b) << "," << 10 * std::sin(b);
    }
    edges << "\"/><edge id=\"in_" << arm[i] << "\" from=\"o" << arm[i] << "\" to=\"r" << arm[i]
          << "\" numLanes=\"2\" speed=\"13.89\"/><edge id=\"out_" << arm[i] << "\" from=\"r"
          << arm[i] << "\" to=\"o" << arm[i] << "\" numLanes=\"2\" speed=\"13.89\"/>";
  }
  edges << "<roundabout nodes=\"rE rN rW rS\" edges=\"ring_EN ring_NW ring_WS ring_SE\"/>";
  const std::string net =
      dir.Build("rb", nodes.str(), edges.str(), "--no-turnarounds --rectangular-lane-cut");
  std::unique_ptr<World> world = World::Open(On(net, {"in_E", "ring_EN", "out_N"}), 1);
  const Map& map = world->map();
  const scoring::MapIndex index = scoring::BuildMapIndex(map, world->route());
  int connectors = 0, points_outside_shape = 0;
  for (const Lane& lane : map.lanes) {
    if (!lane.is_connector) continue;
    ++connectors;
    for (const Point2& p : lane.centerline) {
      SCOPED_TRACE(lane.id);
      EXPECT_TRUE(index.intersections.AnyContains(p) || index.drivable.AnyContains(p));
      // Where SUMO's own junction shape leaves the point out.
      const std::string junction =
          lane.road_segment_id.substr(1, lane.road_segment_id.rfind('_') - 1);
      std::vector<Point2> shape;
      for (const auto& xy : world->sumo().JunctionShape(junction)) shape.push_back(xy);
      points_outside_shape += shape.size() >= 3 && !scoring::PointStrictlyInside(shape, p);
    }
  }
  EXPECT_GT(connectors, 8);
  EXPECT_GT(points_outside_shape, 0);  // the case this test is about does occur
}

// Points `lateral_m` left of a polyline every `step_m` along it, skipping `margin_m` at each end.
std::vector<Point2> OffsetSamples(const std::vector<Point2>& line, double lateral_m, double step_m,
                                  double margin_m) {
  std::vector<Point2> out;
  const double length = PolylineLength(line);
  double along = 0.0;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Point2 a = line[i], b = line[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len <= 0.0) continue;
    const double nx = -(b.y - a.y) / len, ny = (b.x - a.x) / len;
    for (double s = std::fmod(step_m - std::fmod(along, step_m), step_m); s < len; s += step_m) {
      const double at = along + s;
      if (at < margin_m || at > length - margin_m) continue;
      const double f = s / len;
      out.push_back(
          {a.x + f * (b.x - a.x) + nx * lateral_m, a.y + f * (b.y - a.y) + ny * lateral_m});
    }
    along += len;
  }
  return out;
}

// A curved two-way road, one lane each way (the rural families' road): each direction's lane
// polygon is its own offset centerline's buffer, and the two miss each other by millimetres
// along the centre line. A car straddling it is on the road: every point within 1 cm of the
// shared edge is drivable, and the road's outer edges stay where they were.
TEST(SumoMap, TheCentreLineOfACurvedTwoWayRoadIsDrivable) {
  const NetDir dir;
  std::ostringstream shape, back;
  for (int k = 0; k <= 45; ++k) {
    const double x = 10.0 * k, y = 40.0 * std::sin(2.0 * kPi * x / 450.0);
    shape << (k ? " " : "") << x << "," << y;
  }
  for (int k = 45; k >= 0; --k) {
    const double x = 10.0 * k, y = 40.0 * std::sin(2.0 * kPi * x / 450.0);
    back << (k < 45 ? " " : "") << x << "," << y;
  }
  const std::string net = dir.Build(
      "curvy", R"(<node id="a" x="0" y="0"/><node id="b" x="450" y="0"/>)",
      R"(<edge id="east" from="a" to="b" numLanes="1" speed="22.22" width="3.5" shape=")" +
          shape.str() +
          R"("/><edge id="west" from="b" to="a" numLanes="1" speed="22.22" width="3.5" shape=")" +
          back.str() + R"("/>)",
      "--no-turnarounds");
  std::unique_ptr<World> world = World::Open(On(net, {"east"}), 1);
  const Map& map = world->map();
  const scoring::MapIndex index = scoring::BuildMapIndex(map, world->route());
  const Lane& east = LaneById(map, "east_0");
  const double half = 0.5 * east.width_m;
  int sampled = 0, off = 0;
  for (double delta : {-0.01, -0.005, -0.002, 0.0, 0.002, 0.005, 0.01}) {
    for (const Point2& p : OffsetSamples(east.centerline, half + delta, 0.1, 5.0)) {
      ++sampled;
      off += !index.drivable.AnyContains(p);
    }
  }
  EXPECT_GT(sampled, 20000);
  EXPECT_EQ(off, 0) << off << " of " << sampled << " points along the centre line are off-road";
  // 5 cm beyond either outer edge is off the road.
  int outside_drivable = 0, outside = 0;
  for (double lateral : {-(half + 0.05), 3.0 * half + 0.05}) {
    for (const Point2& p : OffsetSamples(east.centerline, lateral, 1.0, 5.0)) {
      ++outside;
      outside_drivable += index.drivable.AnyContains(p);
    }
  }
  EXPECT_GT(outside, 800);
  EXPECT_EQ(outside_drivable, 0);
}

// SUMO's lane changes move sideways over kLaneChangeDurationS, for agents and SUMO's own ego: on a
// straight dense three-lane road no agent moves sideways faster than 2 m/s (a default SUMO lane
// change jumps 3.2 m in one 0.1 s step: 32 m/s), and lane changes still happen.
TEST(SumoLaneChanges, TakeTimeAndStillHappen) {
  const NetDir dir;
  const std::string net =
      dir.Build("straight", R"(<node id="A" x="0" y="0"/><node id="B" x="1500" y="0"/>)",
                R"(<edge id="AB" from="A" to="B" numLanes="3" speed="30"/>)", "--no-turnarounds");
  scenarios::ScenarioSpec s = On(net, {"AB"});
  s.duration_s = 40.0;
  s.warmup_s = 30.0;
  s.ego.start_position_m = 200.0;
  s.ego.start_speed_mps = 15.0;
  s.flows.push_back({"AB", "AB", 3600.0, 0.0, 3600.0, "car", "random", "random"});
  s.flows.push_back({"AB", "AB", 600.0, 0.0, 3600.0, "truck", "0", "random"});
  for (const bool sumo_ego : {false, true}) {
    SCOPED_TRACE(sumo_ego ? "SUMO drives the ego" : "no ego");
    const TrafficRecording rec = sumo_ego ? RecordLoggedDrive(s, 7, 0.0) : RecordTraffic(s, 7, 0.0);
    double fastest_mps = 0.0;
    int lane_changes = 0;
    std::map<std::string, std::pair<double, double>> y_range;  // per agent: min, max
    for (size_t k = 1; k < rec.steps.size(); ++k) {
      std::map<std::string, double> before;
      for (const AgentBox& a : rec.steps[k - 1]) before[a.id] = a.X_W_center.y;
      for (const AgentBox& a : rec.steps[k]) {
        auto it = before.find(a.id);
        if (it == before.end()) continue;
        fastest_mps = std::max(fastest_mps, std::abs(a.X_W_center.y - it->second) / rec.step_s);
        auto [r, fresh] = y_range.emplace(a.id, std::make_pair(a.X_W_center.y, a.X_W_center.y));
        r->second.first = std::min(r->second.first, a.X_W_center.y);
        r->second.second = std::max(r->second.second, a.X_W_center.y);
      }
    }
    for (const auto& [id, r] : y_range) lane_changes += r.second - r.first > 3.0;
    EXPECT_LE(fastest_mps, 2.0);
    EXPECT_GT(lane_changes, 0);
    if (sumo_ego) {
      for (size_t k = 1; k < rec.ego.size(); ++k) {
        EXPECT_LE(std::abs(rec.ego[k].X_W_rear_axle.y - rec.ego[k - 1].X_W_rear_axle.y) / 0.1, 2.0)
            << "ego at step " << k;
      }
    }
    std::cerr << (sumo_ego ? "with SUMO's ego: " : "no ego: ") << "fastest sideways " << fastest_mps
              << " m/s, " << lane_changes << " agents changed lanes\n";
  }
}

}  // namespace
}  // namespace wrft::harness
