// What the renderer draws, with no GL in sight (MuJoCo's mjvScene idea): triangle meshes in the
// world frame (x east, y north, z up, m), each vertex with a colour, a semantic class and an
// instance id. The static part comes from the map and a seed and is built once per map; the
// dynamic part (agents, traffic lights) per frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/agent_box.h"
#include "core/map.h"
#include "render/semantic.h"

namespace wrft::render {

struct Vertex {
  float x, y, z;      // world, m, less the mesh's origin
  float nx, ny, nz;   // unit normal
  uint8_t r, g, b;    // base colour
  uint8_t semantic;   // SemanticClass
  uint32_t instance;  // 0 for stuff (road, terrain, ...), else a per-object id
};

// A run of vertices forming one object, with its bounding sphere, for view culling.
struct MeshPart {
  uint32_t first = 0;
  uint32_t count = 0;
  float center[3] = {0, 0, 0};  // world, m, less the mesh's origin
  float radius_m = 0.0f;
};

struct Mesh {
  // The world point (m) that vertices and part centres are relative to: (0, 0) for a map within
  // 8 km of it, else the map's centre (MeshOrigin), so that float vertices keep millimetres on a
  // network in UTM coordinates (4e6 m, where a float's step is 0.5 m and lane markings vanish).
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  std::vector<Vertex> vertices;  // triangles: every 3 vertices one face
  // Optional: objects. Empty means one part, never culled; otherwise only the vertices of some
  // part are drawn, so every object must have one.
  std::vector<MeshPart> parts;
};

struct TrafficLightState {
  std::string connector_lane_id;  // lights stand at the start of this junction lane
  char state = 'G';               // SUMO letter: r/R red, y/Y yellow, g/G green, o off
};

struct StaticSceneParams {
  uint64_t seed = 0;  // placement of buildings, trees and poles
  bool roadside_objects = true;
  double terrain_margin_m = 200.0;  // ground plane extends this far beyond the map
};

// The origin both meshes of `map` are built about (Mesh::origin_x_m): (0, 0) when every lane and
// junction lies within 8 km of it, else the centre of their bounds rounded to the metre.
Point2 MeshOrigin(const Map& map);

// Roads, junctions, sidewalks, markings, stop lines, terrain and roadside objects of `map`.
Mesh BuildStaticMesh(const Map& map, const StaticSceneParams& params);

// Agents (body, cabin, wheels by class; a colour per id) and traffic lights at their stop lines.
// instance ids: 1 + index into `agents`; traffic lights 100000 + index.
Mesh BuildDynamicMesh(const std::vector<AgentBox>& agents,
                      const std::vector<TrafficLightState>& lights, const Map& map);
// The same about `origin`, the static mesh's (MeshOrigin(map), known already: no pass over the
// map).
Mesh BuildDynamicMesh(const std::vector<AgentBox>& agents,
                      const std::vector<TrafficLightState>& lights, const Map& map,
                      const Point2& origin);

}  // namespace wrft::render
