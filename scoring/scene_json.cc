// JSON <-> ScoringScene with path-precise errors.
#include "scoring/scene_json.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scoring/map_polygons.h"

namespace wrft::scoring {

namespace {

constexpr double kMaxAbsValue = 1e7;

using nlohmann::json;

// Walks a JSON document keeping the path for error messages.
class Reader {
 public:
  Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw SceneFormatError(source_ + ": " + (path.empty() ? "(document)" : path) + ": " + what);
  }
  static const char* TypeName(const json& j) { return j.type_name(); }

  const json& Field(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) Fail(path, std::string("expected an object, got ") + TypeName(obj));
    auto it = obj.find(key);
    if (it == obj.end()) Fail(Join(path, key), "missing (required field)");
    return *it;
  }
  const json* Optional(const json& obj, const std::string& key) const {
    auto it = obj.find(key);
    return it == obj.end() || it->is_null() ? nullptr : &*it;
  }
  double Number(const json& j, const std::string& path) const {
    if (!j.is_number()) Fail(path, std::string("expected a number, got ") + TypeName(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) Fail(path, "expected a finite number");
    // Coordinates are metres in a local frame; beyond this, geometry loses every digit that matters.
    if (std::abs(v) > kMaxAbsValue) Fail(path, "must be within +-1e7 (metres in a local frame)");
    return v;
  }
  double Number(const json& obj, const std::string& key, const std::string& path) const {
    return Number(Field(obj, key, path), Join(path, key));
  }
  double NumberOr(const json& obj, const std::string& key, const std::string& path,
                  double fallback) const {
    const json* j = Optional(obj, key);
    return j ? Number(*j, Join(path, key)) : fallback;
  }
  std::string String(const json& obj, const std::string& key, const std::string& path) const {
    const json& j = Field(obj, key, path);
    if (!j.is_string()) Fail(Join(path, key), std::string("expected a string, got ") + TypeName(j));
    return j.get<std::string>();
  }
  const json& Array(const json& j, const std::string& path) const {
    if (!j.is_array()) Fail(path, std::string("expected an array, got ") + TypeName(j));
    return j;
  }
  std::vector<std::string> Strings(const json& obj, const std::string& key, const std::string& path,
                                   bool required) const {
    std::vector<std::string> out;
    const json* j = required ? &Field(obj, key, path) : Optional(obj, key);
    if (!j) return out;
    const std::string p = Join(path, key);
    Array(*j, p);
    for (size_t i = 0; i < j->size(); ++i) {
      if (!(*j)[i].is_string()) Fail(Index(p, i), "expected a string");
      out.push_back((*j)[i].get<std::string>());
    }
    return out;
  }
  Point2 Xy(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 2) Fail(path, "expected [x, y]");
    return {Number(j[0], Index(path, 0)), Number(j[1], Index(path, 1))};
  }
  std::vector<Point2> Polyline(const json& obj, const std::string& key, const std::string& path,
                               bool required) const {
    std::vector<Point2> out;
    const json* j = required ? &Field(obj, key, path) : Optional(obj, key);
    if (!j) return out;
    const std::string p = Join(path, key);
    Array(*j, p);
    for (size_t i = 0; i < j->size(); ++i) out.push_back(Xy((*j)[i], Index(p, i)));
    // A closed ring repeats its first point; keep rings open.
    if (out.size() > 3 && out.front().x == out.back().x && out.front().y == out.back().y) {
      out.pop_back();
    }
    return out;
  }
  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string Index(const std::string& path, size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

json Parse(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::out_of_range& e) {  // e.g. a number too large for a double: 1e400
    throw SceneFormatError(source + ": not valid JSON: " + e.what());
  } catch (const json::parse_error& e) {
    std::string hint;
    if (text.find("NaN") != std::string::npos || text.find("Infinity") != std::string::npos) {
      hint = " (JSON has no NaN/Infinity; write a non-finite value as null)";
    }
    throw SceneFormatError(source + ": not valid JSON: " + e.what() + hint);
  }
}

Map ReadMap(const Reader& r, const json& j) {
  Map map;
  const json& lanes = r.Array(r.Field(j, "lanes", "map"), "map.lanes");
  for (size_t i = 0; i < lanes.size(); ++i) {
    const std::string p = Reader::Index("map.lanes", i);
    const json& l = lanes[i];
    Lane lane;
    lane.id = r.String(l, "id", p);
    lane.road_segment_id = r.Optional(l, "road_segment") ? r.String(l, "road_segment", p) : "";
    if (const json* c = r.Optional(l, "connector")) {
      if (!c->is_boolean()) r.Fail(Reader::Join(p, "connector"), "expected true or false");
      lane.is_connector = c->get<bool>();
    }
    lane.centerline = r.Polyline(l, "centerline", p, /*required=*/true);
    if (lane.centerline.size() < 2)
      r.Fail(Reader::Join(p, "centerline"), "needs at least 2 points");
    lane.width_m = r.NumberOr(l, "width", p, lane.width_m);
    lane.speed_limit_mps = r.NumberOr(l, "speed_limit", p, std::nan(""));
    lane.polygon.ring = r.Polyline(l, "polygon", p, /*required=*/false);
    lane.successor_ids = r.Strings(l, "successors", p, false);
    lane.predecessor_ids = r.Strings(l, "predecessors", p, false);
    map.lanes.push_back(std::move(lane));
  }
  if (map.lanes.empty()) r.Fail("map.lanes", "the map has no lanes");
  if (const json* segs = r.Optional(j, "road_segments")) {
    r.Array(*segs, "map.road_segments");
    for (size_t i = 0; i < segs->size(); ++i) {
      const std::string p = Reader::Index("map.road_segments", i);
      RoadSegment seg;
      seg.id = r.String((*segs)[i], "id", p);
      seg.lane_ids = r.Strings((*segs)[i], "lanes", p, false);
      seg.polygon.ring = r.Polyline((*segs)[i], "polygon", p, false);
      map.road_segments.push_back(std::move(seg));
    }
  }
  for (const char* layer : {"intersections", "car_parks"}) {
    const json* items = r.Optional(j, layer);
    if (!items) continue;
    const std::string base = std::string("map.") + layer;
    r.Array(*items, base);
    for (size_t i = 0; i < items->size(); ++i) {
      const std::string p = Reader::Index(base, i);
      const std::string id = r.String((*items)[i], "id", p);
      Polygon2 poly{r.Polyline((*items)[i], "polygon", p, true)};
      if (std::string(layer) == "intersections") {
        map.intersections.push_back({id, std::move(poly)});
      } else {
        map.car_parks.push_back({id, std::move(poly)});
      }
    }
  }
  // Lanes that name a road segment not listed form one implicitly (SUMO: the edge).
  for (const Lane& lane : map.lanes) {
    if (lane.road_segment_id.empty() || lane.is_connector) continue;
    bool listed = false;
    for (RoadSegment& seg : map.road_segments) {
      if (seg.id != lane.road_segment_id) continue;
      listed = true;
      if (seg.polygon.ring.empty() &&
          std::find(seg.lane_ids.begin(), seg.lane_ids.end(), lane.id) == seg.lane_ids.end()) {
        seg.lane_ids.push_back(lane.id);
      }
    }
    if (!listed) map.road_segments.push_back({lane.road_segment_id, {lane.id}, {}});
  }
  return map;
}

AgentSample ReadSample(const Reader& r, const json& s, const std::string& p) {
  AgentSample out;
  out.X_W_center = {r.Number(s, "x", p), r.Number(s, "y", p), r.Number(s, "yaw", p)};
  out.velocity_world_mps = {r.NumberOr(s, "vx", p, 0.0), r.NumberOr(s, "vy", p, 0.0)};
  return out;
}

}  // namespace

ScoringScene ParseSceneJson(const std::string& text, const std::string& source) {
  const json doc = Parse(text, source);
  const Reader r(source);
  ScoringScene scene;
  if (!doc.is_object()) r.Fail("", "expected a JSON object at the top level");
  scene.token = r.Optional(doc, "token") ? r.String(doc, "token", "") : "";
  scene.map = ReadMap(r, r.Field(doc, "map", ""));

  const json& route = r.Field(doc, "route", "");
  scene.route.edge_ids = r.Strings(route, "edges", "route", false);
  scene.route.lane_ids = r.Strings(route, "lanes", "route", true);
  if (scene.route.lane_ids.empty()) r.Fail("route.lanes", "the route has no lanes");

  const json& ego = r.Field(doc, "ego", "");
  scene.ego.X_W_rear_axle = {r.Number(ego, "x", "ego"), r.Number(ego, "y", "ego"),
                             r.Number(ego, "yaw", "ego")};
  scene.ego.velocity_body_mps = {r.Number(ego, "vx", "ego"), r.NumberOr(ego, "vy", "ego", 0.0)};
  scene.ego.acceleration_body_mps2 = {r.NumberOr(ego, "ax", "ego", 0.0),
                                      r.NumberOr(ego, "ay", "ego", 0.0)};
  scene.ego.yaw_rate_radps = r.NumberOr(ego, "yaw_rate", "ego", 0.0);
  scene.ego.yaw_accel_radps2 = r.NumberOr(ego, "yaw_accel", "ego", 0.0);
  scene.ego.steering_angle_rad = r.NumberOr(ego, "steering_angle", "ego", 0.0);
  scene.ego.time_s = r.NumberOr(ego, "time", "ego", 0.0);
  // EPDMS's history comfort: past ego states, oldest first, the last at or before "time".
  if (const json* history = r.Optional(doc, "ego_history")) {
    r.Array(*history, "ego_history");
    for (size_t i = 0; i < history->size(); ++i) {
      const std::string p = Reader::Index("ego_history", i);
      const json& h = (*history)[i];
      EgoState e;
      e.time_s = r.Number(h, "time", p);
      e.X_W_rear_axle = {r.Number(h, "x", p), r.Number(h, "y", p), r.Number(h, "yaw", p)};
      e.velocity_body_mps = {r.NumberOr(h, "vx", p, 0.0), r.NumberOr(h, "vy", p, 0.0)};
      e.acceleration_body_mps2 = {r.NumberOr(h, "ax", p, 0.0), r.NumberOr(h, "ay", p, 0.0)};
      if (!scene.ego_history.empty() && !(e.time_s > scene.ego_history.back().time_s)) {
        r.Fail(Reader::Join(p, "time"), "history times must increase");
      }
      scene.ego_history.push_back(e);
    }
    if (!scene.ego_history.empty() && scene.ego_history.back().time_s > scene.ego.time_s) {
      r.Fail("ego_history", "the last history state is after ego.time");
    }
    // The current state ends the history, as in closed loop.
    if (!scene.ego_history.empty() && scene.ego_history.back().time_s < scene.ego.time_s) {
      scene.ego_history.push_back(scene.ego);
    }
  }

  scene.agent_dt_s = r.NumberOr(doc, "agent_dt", "", 0.1);
  if (std::abs(scene.agent_dt_s - 0.1) > 1e-9) {
    r.Fail("agent_dt", "must be 0.1 (agent futures are sampled at 10 Hz)");
  }
  if (const json* agents = r.Optional(doc, "agents")) {
    r.Array(*agents, "agents");
    for (size_t i = 0; i < agents->size(); ++i) {
      const std::string p = Reader::Index("agents", i);
      const json& a = (*agents)[i];
      AgentTrack track;
      track.id = r.String(a, "id", p);
      try {
        track.cls = AgentClassFromString(r.String(a, "class", p));
      } catch (const std::invalid_argument& e) {
        r.Fail(Reader::Join(p, "class"), e.what());
      }
      track.length_m = r.Number(a, "length", p);
      track.width_m = r.Number(a, "width", p);
      if (!(track.length_m > 0.0) || !(track.width_m > 0.0)) {
        r.Fail(p, "agent polygon has zero area (length and width must be > 0)");
      }
      if (const json* pose = r.Optional(a, "pose")) {  // static: one pose, present throughout
        const AgentSample s = ReadSample(r, *pose, Reader::Join(p, "pose"));
        track.steps.assign(51, s);
      } else {
        const std::string fp = Reader::Join(p, "future");
        const json& future = r.Array(r.Field(a, "future", p), fp);
        for (size_t k = 0; k < future.size(); ++k) {
          if (future[k].is_null()) {
            track.steps.push_back(std::nullopt);
          } else {
            track.steps.push_back(ReadSample(r, future[k], Reader::Index(fp, k)));
          }
        }
      }
      scene.agents.push_back(std::move(track));
    }
  }
  scene.red_light_lane_ids = r.Strings(doc, "red_light_lanes", "", false);
  if (const json* frames = r.Optional(doc, "red_light_lanes_per_frame")) {
    r.Array(*frames, "red_light_lanes_per_frame");
    for (size_t f = 0; f < frames->size(); ++f) {
      const std::string p = Reader::Index("red_light_lanes_per_frame", f);
      if (!(*frames)[f].is_array()) r.Fail(p, "expected an array of lane ids");
      std::vector<std::string> ids;
      for (size_t i = 0; i < (*frames)[f].size(); ++i) {
        if (!(*frames)[f][i].is_string()) r.Fail(Reader::Index(p, i), "expected a lane id");
        ids.push_back((*frames)[f][i].get<std::string>());
      }
      scene.red_light_lane_ids_per_frame.push_back(std::move(ids));
    }
  }
  try {
    CompleteMapPolygons(scene.map, source);
  } catch (const std::invalid_argument& e) {
    throw SceneFormatError(e.what());
  }
  for (size_t i = 0; i < scene.route.lane_ids.size(); ++i) {
    if (!scene.map.FindLane(scene.route.lane_ids[i])) {
      r.Fail(Reader::Index("route.lanes", i),
             "unknown lane '" + scene.route.lane_ids[i] + "' (not in map.lanes)");
    }
  }
  return scene;
}

ScoringScene LoadSceneFile(const std::string& path) {
  if (std::filesystem::exists(path) && !std::filesystem::is_regular_file(path))
    throw SceneFormatError(path + ": not a regular file (a folder, FIFO or device)");
  std::ifstream in(path);
  if (!in) throw SceneFormatError(path + ": cannot open scene file");
  std::stringstream buf;
  buf << in.rdbuf();
  return ParseSceneJson(buf.str(), path);
}

namespace {
json PolylineJson(const std::vector<Point2>& pts) {
  json out = json::array();
  for (const Point2& p : pts) out.push_back({p.x, p.y});
  return out;
}
}  // namespace

std::string SceneToJson(const ScoringScene& scene) {
  json doc;
  doc["token"] = scene.token;
  json lanes = json::array();
  for (const Lane& l : scene.map.lanes) {
    json lj = {{"id", l.id},
               {"road_segment", l.road_segment_id},
               {"connector", l.is_connector},
               {"centerline", PolylineJson(l.centerline)},
               {"width", l.width_m},
               {"polygon", PolylineJson(l.polygon.ring)},
               {"successors", l.successor_ids},
               {"predecessors", l.predecessor_ids}};
    if (std::isfinite(l.speed_limit_mps)) lj["speed_limit"] = l.speed_limit_mps;
    lanes.push_back(lj);
  }
  json segs = json::array();
  for (const RoadSegment& s : scene.map.road_segments) {
    segs.push_back(
        {{"id", s.id}, {"lanes", s.lane_ids}, {"polygon", PolylineJson(s.polygon.ring)}});
  }
  json inters = json::array(), parks = json::array();
  for (const Intersection& s : scene.map.intersections) {
    inters.push_back({{"id", s.id}, {"polygon", PolylineJson(s.polygon.ring)}});
  }
  for (const CarPark& s : scene.map.car_parks) {
    parks.push_back({{"id", s.id}, {"polygon", PolylineJson(s.polygon.ring)}});
  }
  doc["map"] = {
      {"lanes", lanes}, {"road_segments", segs}, {"intersections", inters}, {"car_parks", parks}};
  doc["route"] = {{"edges", scene.route.edge_ids}, {"lanes", scene.route.lane_ids}};
  const EgoState& e = scene.ego;
  doc["ego"] = {{"x", e.X_W_rear_axle.x},          {"y", e.X_W_rear_axle.y},
                {"yaw", e.X_W_rear_axle.yaw_rad},  {"vx", e.velocity_body_mps.x},
                {"vy", e.velocity_body_mps.y},     {"ax", e.acceleration_body_mps2.x},
                {"ay", e.acceleration_body_mps2.y}, {"yaw_rate", e.yaw_rate_radps},
                {"yaw_accel", e.yaw_accel_radps2}, {"steering_angle", e.steering_angle_rad},
                {"time", e.time_s}};
  if (!scene.ego_history.empty()) {
    json history = json::array();
    for (const EgoState& h : scene.ego_history) {
      history.push_back({{"time", h.time_s}, {"x", h.X_W_rear_axle.x}, {"y", h.X_W_rear_axle.y},
                         {"yaw", h.X_W_rear_axle.yaw_rad}, {"vx", h.velocity_body_mps.x},
                         {"vy", h.velocity_body_mps.y}, {"ax", h.acceleration_body_mps2.x},
                         {"ay", h.acceleration_body_mps2.y}});
    }
    doc["ego_history"] = history;
  }
  if (!scene.red_light_lane_ids_per_frame.empty())
    doc["red_light_lanes_per_frame"] = scene.red_light_lane_ids_per_frame;
  doc["agent_dt"] = scene.agent_dt_s;
  json agents = json::array();
  for (const AgentTrack& a : scene.agents) {
    json future = json::array();
    for (const auto& s : a.steps) {
      if (!s) {
        future.push_back(nullptr);
        continue;
      }
      future.push_back({{"x", s->X_W_center.x},
                        {"y", s->X_W_center.y},
                        {"yaw", s->X_W_center.yaw_rad},
                        {"vx", s->velocity_world_mps.x},
                        {"vy", s->velocity_world_mps.y}});
    }
    agents.push_back({{"id", a.id},
                      {"class", AgentClassName(a.cls)},
                      {"length", a.length_m},
                      {"width", a.width_m},
                      {"future", future}});
  }
  doc["agents"] = agents;
  doc["red_light_lanes"] = scene.red_light_lane_ids;
  return doc.dump(1);
}

Trajectory ParseTrajectoryJson(const std::string& text, const std::string& source) {
  const json doc = Parse(text, source);
  const Reader r(source);
  std::vector<TrajectoryPoint> pts;
  if (!doc.is_object()) r.Fail("", "expected an object with \"poses\" or \"points\"");
  // Plans may carry NaN (as null): they are scored as invalid, not rejected here.
  auto read_rows = [&](const char* key, size_t width) {
    const json& rows = r.Array(r.Field(doc, key, ""), key);
    for (size_t i = 0; i < rows.size(); ++i) {
      const std::string p = Reader::Index(key, i);
      if (!rows[i].is_array() || rows[i].size() != width) {
        r.Fail(p, width == 3 ? "expected [x, y, yaw]" : "expected [t, x, y, yaw]");
      }
      std::vector<double> v;
      for (size_t c = 0; c < width; ++c) {
        const json& cell = rows[i][c];
        v.push_back(cell.is_null() ? std::numeric_limits<double>::quiet_NaN()
                                   : r.Number(cell, Reader::Index(p, c)));
      }
      pts.push_back(width == 3 ? TrajectoryPoint{0.0, v[0], v[1], v[2]}
                               : TrajectoryPoint{v[0], v[1], v[2], v[3]});
    }
  };
  if (doc.contains("points")) {
    read_rows("points", 4);
    return Trajectory(std::move(pts));
  }
  read_rows("poses", 3);
  const double interval = r.NumberOr(doc, "interval", "", 0.5);
  if (!(interval > 0.0)) r.Fail("interval", "must be > 0 s");
  return Trajectory::FromPoses(pts, interval);
}

std::vector<Trajectory> ParseTrajectoryJsonLines(const std::string& text,
                                                 const std::string& source) {
  std::vector<Trajectory> out;
  std::istringstream lines(text);
  std::string line;
  int line_no = 0;
  while (std::getline(lines, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    out.push_back(ParseTrajectoryJson(line, source + ":" + std::to_string(line_no)));
  }
  return out;
}

}  // namespace wrft::scoring
