// Static map geometry and per-frame agent geometry as flat-shaded triangles.
#include "render/render_scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "core/polygon2.h"
#include "render/triangulate.h"

namespace wrft::render {

namespace {

struct Rgb {
  uint8_t r, g, b;
};

struct V3 {
  double x, y, z;
};

void AddTriangle(Mesh* mesh, const V3& a, const V3& b, const V3& c, Rgb color, SemanticClass sem,
                 uint32_t instance) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (len < 1e-12) return;
  nx /= len, ny /= len, nz /= len;
  for (const V3& p : {a, b, c}) {
    mesh->vertices.push_back(
        {static_cast<float>(p.x - mesh->origin_x_m), static_cast<float>(p.y - mesh->origin_y_m),
         static_cast<float>(p.z), static_cast<float>(nx), static_cast<float>(ny),
         static_cast<float>(nz), color.r, color.g, color.b, static_cast<uint8_t>(sem), instance});
  }
}

// Quad a-b-c-d (counter-clockwise seen from outside).
void AddQuad(Mesh* mesh, const V3& a, const V3& b, const V3& c, const V3& d, Rgb color,
             SemanticClass sem, uint32_t instance) {
  AddTriangle(mesh, a, b, c, color, sem, instance);
  AddTriangle(mesh, a, c, d, color, sem, instance);
}

// An oriented box standing on z0: footprint centred at X (length along its heading), 5 faces.
void AddBox(Mesh* mesh, const Pose2& X, double length, double width, double z0, double height,
            Rgb color, SemanticClass sem, uint32_t instance) {
  const double hl = 0.5 * length, hw = 0.5 * width, z1 = z0 + height;
  const Point2 c[4] = {X * Point2{hl, hw}, X * Point2{-hl, hw}, X * Point2{-hl, -hw},
                       X * Point2{hl, -hw}};
  auto lo = [&](int i) { return V3{c[i].x, c[i].y, z0}; };
  auto hi = [&](int i) { return V3{c[i].x, c[i].y, z1}; };
  AddQuad(mesh, hi(0), hi(1), hi(2), hi(3), color, sem, instance);  // top
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    AddQuad(mesh, lo(j), lo(i), hi(i), hi(j), color, sem, instance);
  }
}

void AddPolygon(Mesh* mesh, const std::vector<Point2>& ring, double z, Rgb color,
                SemanticClass sem) {
  for (const auto& t : Triangulate(ring)) {
    AddTriangle(mesh, {ring[t[0]].x, ring[t[0]].y, z}, {ring[t[1]].x, ring[t[1]].y, z},
                {ring[t[2]].x, ring[t[2]].y, z}, color, sem, 0);
  }
}

// A flat strip of `width_m` along a polyline segment p-q at height z.
void AddStrip(Mesh* mesh, const Point2& p, const Point2& q, double width_m, double z, Rgb color,
              SemanticClass sem) {
  const double dx = q.x - p.x, dy = q.y - p.y, len = std::hypot(dx, dy);
  if (len < 1e-6) return;
  const double nx = -dy / len * 0.5 * width_m, ny = dx / len * 0.5 * width_m;
  AddQuad(mesh, {p.x - nx, p.y - ny, z}, {q.x - nx, q.y - ny, z}, {q.x + nx, q.y + ny, z},
          {p.x + nx, p.y + ny, z}, color, sem, 0);
}

// The polyline shifted sideways (left positive).
std::vector<Point2> Offset(const std::vector<Point2>& line, double offset_m) {
  std::vector<Point2> out;
  for (size_t i = 0; i < line.size(); ++i) {
    const Point2& a = line[i == 0 ? 0 : i - 1];
    const Point2& b = line[i + 1 < line.size() ? i + 1 : i];
    const double h = std::atan2(b.y - a.y, b.x - a.x);
    out.push_back({line[i].x - std::sin(h) * offset_m, line[i].y + std::cos(h) * offset_m});
  }
  return out;
}

// Solid, or dashed (3 m paint, 6 m gap, as common lane dividers).
void AddMarking(Mesh* mesh, const std::vector<Point2>& line, bool dashed) {
  constexpr double kWidth = 0.15, kZ = 0.02, kDash = 3.0, kPeriod = 9.0;
  const Rgb white{235, 235, 235};
  double s = 0.0;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Point2 &a = line[i], &b = line[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (!dashed) {
      AddStrip(mesh, a, b, kWidth, kZ, white, SemanticClass::kLaneMarking);
    } else {
      // Paint the parts of [s, s + len] that fall in [k * period, k * period + dash].
      for (double start = std::floor(s / kPeriod) * kPeriod; start < s + len; start += kPeriod) {
        const double u0 = std::max(start, s), u1 = std::min(start + kDash, s + len);
        if (u1 <= u0) continue;
        const double t0 = (u0 - s) / len, t1 = (u1 - s) / len;
        AddStrip(mesh, {a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y)},
                 {a.x + t1 * (b.x - a.x), a.y + t1 * (b.y - a.y)}, kWidth, kZ, white,
                 SemanticClass::kLaneMarking);
      }
    }
    s += len;
  }
}

int LaneIndex(const std::string& id) {
  const size_t u = id.rfind('_');
  return u == std::string::npos ? 0 : std::atoi(id.c_str() + u + 1);
}

struct Placed {
  std::vector<std::pair<Box2, const std::vector<Point2>*>> keep_out;
  bool Free(const Point2& p) const {
    for (const auto& [b, ring] : keep_out) {
      if (p.x < b.min_x - 1.0 || p.x > b.max_x + 1.0 || p.y < b.min_y - 1.0 ||
          p.y > b.max_y + 1.0) {
        continue;
      }
      // Also keep 1 m clear of the polygon: test the point and four neighbours.
      for (const Point2& q : {p, Point2{p.x + 1, p.y}, Point2{p.x - 1, p.y}, Point2{p.x, p.y + 1},
                              Point2{p.x, p.y - 1}}) {
        if (PointStrictlyInside(*ring, q)) return false;
      }
    }
    return true;
  }
};

// The bounds of every lane and junction polygon (all zero for a map without any).
Box2 RoadBounds(const Map& map) {
  Box2 all{0, 0, 0, 0};
  bool first = true;
  auto grow = [&](const std::vector<Point2>& ring) {
    if (ring.empty()) return;
    const Box2 b = BoundsOf(ring);
    all = first ? b
                : Box2{std::min(all.min_x, b.min_x), std::min(all.min_y, b.min_y),
                       std::max(all.max_x, b.max_x), std::max(all.max_y, b.max_y)};
    first = false;
  };
  for (const Lane& l : map.lanes) grow(l.polygon.ring);
  for (const Intersection& i : map.intersections) grow(i.polygon.ring);
  return all;
}

uint32_t HashId(const std::string& id) {
  uint32_t h = 2166136261u;
  for (char c : id) h = (h ^ static_cast<uint8_t>(c)) * 16777619u;
  return h;
}

// MeshOrigin of a map whose roads have these bounds.
Point2 OriginOfBounds(const Box2& all) {
  constexpr double kFloatExactM = 8000.0;  // a float's step is under 1 mm up to 8,192 m
  if (std::max({std::abs(all.min_x), std::abs(all.max_x), std::abs(all.min_y),
                std::abs(all.max_y)}) <= kFloatExactM) {
    return {0.0, 0.0};
  }
  return {std::round(0.5 * (all.min_x + all.max_x)), std::round(0.5 * (all.min_y + all.max_y))};
}

}  // namespace

Point2 MeshOrigin(const Map& map) { return OriginOfBounds(RoadBounds(map)); }

Mesh BuildStaticMesh(const Map& map, const StaticSceneParams& params) {
  Mesh mesh;
  const Box2 all = RoadBounds(map);
  const Point2 origin = OriginOfBounds(all);
  mesh.origin_x_m = origin.x;
  mesh.origin_y_m = origin.y;
  // Terrain below everything.
  const double m = params.terrain_margin_m;
  AddQuad(&mesh, {all.min_x - m, all.min_y - m, -0.05}, {all.max_x + m, all.min_y - m, -0.05},
          {all.max_x + m, all.max_y + m, -0.05}, {all.min_x - m, all.max_y + m, -0.05},
          {96, 128, 72}, SemanticClass::kTerrain, 0);

  const Rgb asphalt{82, 82, 86}, junction{78, 78, 82}, sidewalk{170, 168, 160};
  // Sidewalks and walking areas raised by a 12 cm curb; crossings at road level with stripes.
  const Rgb curb{150, 148, 140};
  for (const Polygon2& w : map.walkways) {
    constexpr double kCurbM = 0.12;
    AddPolygon(&mesh, w.ring, kCurbM, sidewalk, SemanticClass::kSidewalk);
    for (size_t i = 0; i < w.ring.size(); ++i) {
      const Point2& a = w.ring[i];
      const Point2& b = w.ring[(i + 1) % w.ring.size()];
      AddQuad(&mesh, {a.x, a.y, 0.0}, {b.x, b.y, 0.0}, {b.x, b.y, kCurbM}, {a.x, a.y, kCurbM}, curb,
              SemanticClass::kSidewalk, 0);
    }
  }
  for (const Polygon2& c : map.crossings) {
    AddPolygon(&mesh, c.ring, 0.015, {225, 225, 225}, SemanticClass::kLaneMarking);
  }
  for (const Intersection& i : map.intersections) {
    AddPolygon(&mesh, i.polygon.ring, 0.004, junction, SemanticClass::kRoad);
  }
  for (const Lane& l : map.lanes) {
    AddPolygon(&mesh, l.polygon.ring, l.is_connector ? 0.006 : 0.008, asphalt,
               SemanticClass::kRoad);
  }

  // Markings per road segment: solid at both road edges, dashed between its lanes; stop lines
  // where a lane ends at a junction.
  std::map<std::string, std::vector<const Lane*>> lanes_of;
  for (const Lane& l : map.lanes) {
    if (!l.is_connector) lanes_of[l.road_segment_id].push_back(&l);
  }
  for (auto& [seg, lanes] : lanes_of) {
    std::sort(lanes.begin(), lanes.end(),
              [](const Lane* a, const Lane* b) { return LaneIndex(a->id) < LaneIndex(b->id); });
    for (size_t k = 0; k < lanes.size(); ++k) {
      const Lane& l = *lanes[k];
      if (l.centerline.size() < 2) continue;
      // Dividers sit on the lane boundary; edge lines 0.1 m inside the road.
      AddMarking(&mesh, Offset(l.centerline, -0.5 * l.width_m + (k > 0 ? 0.0 : 0.1)),
                 /*dashed=*/k > 0);
      if (k + 1 == lanes.size())
        AddMarking(&mesh, Offset(l.centerline, 0.5 * l.width_m - 0.1), false);
      const bool into_junction = !l.successor_ids.empty() && !l.successor_ids.front().empty() &&
                                 l.successor_ids.front()[0] == ':';
      if (into_junction) {
        const Point2& a = l.centerline[l.centerline.size() - 2];
        const Point2& b = l.centerline.back();
        const double h = std::atan2(b.y - a.y, b.x - a.x);
        const Pose2 X{b.x - 0.6 * std::cos(h), b.y - 0.6 * std::sin(h), h};
        AddStrip(&mesh, X * Point2{0.0, -0.5 * l.width_m}, X * Point2{0.0, 0.5 * l.width_m}, 0.4,
                 0.021, {235, 235, 235}, SemanticClass::kLaneMarking);
      }
    }
  }

  if (!params.roadside_objects) return mesh;
  // Buildings, trees and poles beside the rightmost lane of each road, clear of every surface.
  Placed placed;
  for (const Lane& l : map.lanes)
    placed.keep_out.push_back({BoundsOf(l.polygon.ring), &l.polygon.ring});
  for (const Intersection& i : map.intersections) {
    placed.keep_out.push_back({BoundsOf(i.polygon.ring), &i.polygon.ring});
  }
  for (const Polygon2& w : map.walkways) placed.keep_out.push_back({BoundsOf(w.ring), &w.ring});
  for (const Polygon2& c : map.crossings) placed.keep_out.push_back({BoundsOf(c.ring), &c.ring});
  std::mt19937_64 rng(params.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  uint32_t instance = 200000;
  for (auto& [seg, lanes] : lanes_of) {
    const Lane& l = *lanes.front();  // rightmost
    double s = 0.0;
    for (size_t i = 0; i + 1 < l.centerline.size(); ++i) {
      const Point2 &a = l.centerline[i], &b = l.centerline[i + 1];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      const double h = std::atan2(b.y - a.y, b.x - a.x);
      for (double t = std::fmod(12.0 - std::fmod(s, 12.0), 12.0); t < len; t += 12.0) {
        const double kind = u(rng), side = 0.5 * l.width_m + 3.0 + 8.0 * u(rng);
        const Pose2 X_lane{a.x + t / len * (b.x - a.x), a.y + t / len * (b.y - a.y), h};
        const Pose2 X = X_lane * Pose2{0.0, -side - (kind < 0.3 ? 6.0 : 0.0), 0.0};
        const Point2 p{X.x, X.y};
        if (kind < 0.3) {  // building
          const double len_b = 8.0 + 7.0 * u(rng), wid_b = 8.0 + 6.0 * u(rng);
          const double height = 6.0 + 14.0 * u(rng);
          bool clear = placed.Free(p);
          for (const Point2& c :
               {X * Point2{len_b / 2, wid_b / 2}, X * Point2{-len_b / 2, wid_b / 2},
                X * Point2{len_b / 2, -wid_b / 2}, X * Point2{-len_b / 2, -wid_b / 2}}) {
            clear = clear && placed.Free(c);
          }
          if (!clear) continue;
          const uint8_t shade = static_cast<uint8_t>(150 + 60 * u(rng));
          AddBox(&mesh, X, len_b, wid_b, 0.0, height,
                 {shade, static_cast<uint8_t>(shade - 20), static_cast<uint8_t>(shade - 45)},
                 SemanticClass::kBuilding, instance++);
        } else if (kind < 0.8) {  // tree: trunk and crown
          if (!placed.Free(p)) continue;
          AddBox(&mesh, X, 0.35, 0.35, 0.0, 2.2, {95, 70, 45}, SemanticClass::kVegetation,
                 instance);
          const double crown = 2.5 + 1.5 * u(rng);
          AddBox(&mesh, X, crown, crown, 2.0, crown,
                 {50, static_cast<uint8_t>(110 + 40 * u(rng)), 45}, SemanticClass::kVegetation,
                 instance++);
        } else {  // pole
          if (!placed.Free(p)) continue;
          AddBox(&mesh, X, 0.2, 0.2, 0.0, 6.0, {140, 140, 145}, SemanticClass::kPole, instance++);
        }
      }
      s += len;
    }
  }
  return mesh;
}

Mesh BuildDynamicMesh(const std::vector<AgentBox>& agents,
                      const std::vector<TrafficLightState>& lights, const Map& map) {
  return BuildDynamicMesh(agents, lights, map, MeshOrigin(map));
}

Mesh BuildDynamicMesh(const std::vector<AgentBox>& agents,
                      const std::vector<TrafficLightState>& lights, const Map& map,
                      const Point2& origin) {
  Mesh mesh;
  mesh.origin_x_m = origin.x;
  mesh.origin_y_m = origin.y;
  for (size_t i = 0; i < agents.size(); ++i) {
    const AgentBox& a = agents[i];
    const uint32_t part_first = static_cast<uint32_t>(mesh.vertices.size());
    const uint32_t inst = static_cast<uint32_t>(i + 1);
    const uint32_t h = HashId(a.id);
    const Rgb paint{static_cast<uint8_t>(40 + h % 200), static_cast<uint8_t>(40 + (h >> 8) % 200),
                    static_cast<uint8_t>(40 + (h >> 16) % 200)};
    const Pose2& X = a.X_W_center;
    const double L = a.length_m, W = a.width_m, H = std::max(a.height_m, 0.5);
    switch (a.cls) {
      case AgentClass::kPedestrian:
        AddBox(&mesh, X, 0.3, 0.45, 0.0, 0.85 * H, paint, SemanticClass::kPedestrian, inst);
        AddBox(&mesh, X, 0.22, 0.22, 0.85 * H, 0.15 * H, {225, 190, 160},
               SemanticClass::kPedestrian, inst);
        break;
      case AgentClass::kBicycle:
        AddBox(&mesh, X, L, 0.12, 0.3, 0.6, {30, 30, 30}, SemanticClass::kCyclist, inst);
        AddBox(&mesh, X, 0.4, 0.4, 0.9, 0.8, paint, SemanticClass::kCyclist, inst);
        break;
      case AgentClass::kStaticObject:
        AddBox(&mesh, X, L, W, 0.0, H, {240, 120, 20}, SemanticClass::kPole, inst);
        break;
      default: {  // car, truck, bus: body, cabin, four wheels
        const double wheel = std::min(0.7, 0.35 * H);
        AddBox(&mesh, X, L, W, 0.5 * wheel, 0.45 * H, paint, SemanticClass::kVehicle, inst);
        const double cabin_len = a.cls == AgentClass::kCar ? 0.5 * L : 0.95 * L;
        AddBox(&mesh, X * Pose2{a.cls == AgentClass::kCar ? -0.08 * L : 0.0, 0.0, 0.0}, cabin_len,
               0.92 * W, 0.5 * wheel + 0.45 * H, H - 0.5 * wheel - 0.45 * H,
               {static_cast<uint8_t>(paint.r / 2 + 40), static_cast<uint8_t>(paint.g / 2 + 40),
                static_cast<uint8_t>(paint.b / 2 + 50)},
               SemanticClass::kVehicle, inst);
        for (double sx : {0.5 * L - 0.9, -0.5 * L + 0.9}) {
          for (double sy : {0.5 * W - 0.1, -0.5 * W + 0.1}) {
            AddBox(&mesh, X * Pose2{sx, sy, 0.0}, wheel, 0.25, 0.0, wheel, {25, 25, 25},
                   SemanticClass::kVehicle, inst);
          }
        }
      }
    }
    MeshPart part;
    part.first = part_first;
    part.count = static_cast<uint32_t>(mesh.vertices.size()) - part_first;
    part.center[0] = static_cast<float>(X.x - mesh.origin_x_m);
    part.center[1] = static_cast<float>(X.y - mesh.origin_y_m);
    part.center[2] = static_cast<float>(0.5 * H);
    part.radius_m = static_cast<float>(0.5 * std::sqrt(L * L + W * W + H * H) + 0.5);
    mesh.parts.push_back(part);
  }
  // One light per stop position (several junction lanes start at the same place).
  std::set<std::pair<long, long>> seen;
  for (size_t i = 0; i < lights.size(); ++i) {
    const Lane* lane = map.FindLane(lights[i].connector_lane_id);
    if (!lane || lane->centerline.size() < 2) continue;
    const Point2 &a = lane->centerline[0], &b = lane->centerline[1];
    const double h = std::atan2(b.y - a.y, b.x - a.x);
    const Pose2 X = Pose2{a.x, a.y, h} * Pose2{-0.5, -0.5 * lane->width_m - 0.6, 0.0};
    if (!seen.insert({std::lround(X.x), std::lround(X.y)}).second) continue;
    const uint32_t inst = static_cast<uint32_t>(100000 + i);
    const uint32_t part_first = static_cast<uint32_t>(mesh.vertices.size());
    const char s = lights[i].state;
    const Rgb lamp = (s == 'r' || s == 'R' || s == 'u') ? Rgb{255, 30, 30}
                     : (s == 'y' || s == 'Y')           ? Rgb{255, 200, 20}
                     : (s == 'o' || s == 'O')           ? Rgb{60, 60, 60}
                                                        : Rgb{30, 230, 60};
    AddBox(&mesh, X, 0.15, 0.15, 0.0, 3.0, {90, 90, 95}, SemanticClass::kPole, inst);
    AddBox(&mesh, X, 0.35, 0.35, 3.0, 0.9, {35, 35, 35}, SemanticClass::kTrafficLight, inst);
    AddBox(&mesh, X * Pose2{-0.2, 0.0, 0.0}, 0.06, 0.26, 3.3, 0.3, lamp,
           SemanticClass::kTrafficLight, inst);
    // A part of its own: once any agent made a part, the renderer draws the parts alone, so a
    // light outside every part was never drawn beside traffic.
    MeshPart part;
    part.first = part_first;
    part.count = static_cast<uint32_t>(mesh.vertices.size()) - part_first;
    part.center[0] = static_cast<float>(X.x - mesh.origin_x_m);
    part.center[1] = static_cast<float>(X.y - mesh.origin_y_m);
    part.center[2] = 1.95f;  // the pole's and housing's vertical middle (0 .. 3.9 m)
    part.radius_m = 2.5f;    // covers 3.9 m of height and the housing's 0.35 m square
    mesh.parts.push_back(part);
  }
  return mesh;
}

}  // namespace wrft::render
