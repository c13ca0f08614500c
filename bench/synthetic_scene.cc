#include "bench/synthetic_scene.h"

#include <random>
#include <string>

#include "scoring/map_polygons.h"

namespace wrft::bench {

scoring::ScoringScene SyntheticScene(int num_lanes, int num_agents, unsigned seed) {
  constexpr int kLanesPerSegment = 5;
  constexpr double kSegmentM = 50.0, kLaneWidthM = 3.5;
  const int segments = std::max(1, num_lanes / kLanesPerSegment);
  scoring::ScoringScene scene;
  scene.token = "synthetic";
  for (int s = 0; s < segments; ++s) {
    RoadSegment seg{"seg" + std::to_string(s), {}, {}};
    const double x0 = -100.0 + s * kSegmentM, x1 = x0 + kSegmentM;
    for (int l = 0; l < kLanesPerSegment; ++l) {
      Lane lane;
      lane.id = seg.id + "_" + std::to_string(l);
      lane.road_segment_id = seg.id;
      const double y0 = (l - 2.5) * kLaneWidthM, y1 = y0 + kLaneWidthM, yc = 0.5 * (y0 + y1);
      lane.centerline = {{x0, yc}, {x1, yc}};
      lane.width_m = kLaneWidthM;
      lane.speed_limit_mps = 15.0;
      lane.polygon.ring = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
      if (s + 1 < segments)
        lane.successor_ids = {"seg" + std::to_string(s + 1) + "_" + std::to_string(l)};
      seg.lane_ids.push_back(lane.id);
      scene.route.lane_ids.push_back(lane.id);
      scene.map.lanes.push_back(std::move(lane));
    }
    scene.route.edge_ids.push_back(seg.id);
    scene.map.road_segments.push_back(std::move(seg));
  }
  scoring::CompleteMapPolygons(scene.map, "synthetic");
  scene.ego.X_W_rear_axle = {0.0, -1.75 + 0.0 * kLaneWidthM, 0.0};
  scene.ego.velocity_body_mps = {10.0, 0.0};

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> along(-40.0, 90.0), speed(0.0, 14.0);
  std::uniform_int_distribution<int> lane(0, kLanesPerSegment - 1);
  for (int i = 0; i < num_agents; ++i) {
    scoring::AgentTrack a;
    a.id = "agent" + std::to_string(i);
    a.cls = AgentClass::kCar;
    a.length_m = 4.5;
    a.width_m = 1.8;
    const double x = along(rng), y = (lane(rng) - 2) * kLaneWidthM - 1.75 + 1.75, v = speed(rng);
    for (int k = 0; k <= 50; ++k) {
      a.steps.push_back(scoring::AgentSample{{x + v * 0.1 * k, y, 0.0}, {v, 0.0}});
    }
    scene.agents.push_back(std::move(a));
  }
  return scene;
}

std::vector<Trajectory> SyntheticPlans(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> speed(0.0, 15.0), lateral(-3.0, 3.0);
  std::vector<Trajectory> plans;
  for (int p = 0; p < count; ++p) {
    const double v = speed(rng), lat = lateral(rng);
    std::vector<TrajectoryPoint> pts;
    for (int i = 1; i <= 8; ++i) {
      const double t = 0.5 * i;
      pts.push_back({t, v * t, lat * t / 4.0, 0.0});
    }
    plans.emplace_back(std::move(pts));
  }
  return plans;
}

}  // namespace wrft::bench
