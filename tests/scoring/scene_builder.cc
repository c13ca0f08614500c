#include "tests/scoring/scene_builder.h"

#include "scoring/map_polygons.h"
#include "scoring/pdm_closed.h"

namespace wrft::scoring::testing {

ScoringScene StraightRoadScene(double ego_speed_mps, const RoadSpec& road) {
  ScoringScene scene;
  scene.token = "straight";
  RoadSegment seg{"road", {}, {}};
  for (int i = 0; i < road.num_lanes; ++i) {
    Lane lane;
    lane.id = "road_" + std::to_string(i);
    lane.road_segment_id = "road";
    const double y_lo = -kLaneWidthM + i * kLaneWidthM, y_hi = y_lo + kLaneWidthM;
    const double yc = 0.5 * (y_lo + y_hi);
    lane.centerline = {{road.x_begin_m, yc}, {road.x_end_m, yc}};
    lane.width_m = kLaneWidthM;
    lane.speed_limit_mps = road.speed_limit_mps;
    lane.polygon.ring = {
        {road.x_begin_m, y_lo}, {road.x_end_m, y_lo}, {road.x_end_m, y_hi}, {road.x_begin_m, y_hi}};
    seg.lane_ids.push_back(lane.id);
    scene.route.lane_ids.push_back(lane.id);
    scene.map.lanes.push_back(lane);
  }
  scene.route.edge_ids = {"road"};
  scene.map.road_segments.push_back(seg);
  CompleteMapPolygons(scene.map, "test scene");
  scene.ego.X_W_rear_axle = {0.0, kLane0CenterY, 0.0};
  scene.ego.velocity_body_mps = {ego_speed_mps, 0.0};
  return scene;
}

AgentTrack ConstantVelocityAgent(const std::string& id, AgentClass cls, const Pose2& X0,
                                 const Point2& v, double length_m, double width_m) {
  AgentTrack a;
  a.id = id;
  a.cls = cls;
  a.length_m = length_m;
  a.width_m = width_m;
  for (int k = 0; k <= 50; ++k) {
    const double t = 0.1 * k;
    a.steps.push_back(AgentSample{{X0.x + v.x * t, X0.y + v.y * t, X0.yaw_rad}, v});
  }
  return a;
}

ProposalScore ScoreOne(const ScoringScene& scene, const Trajectory& plan) {
  const PdmScorer scorer(scene);
  const PdmClosedPlan reference = PlanPdmClosed(scorer);
  return scorer.ScorePlans(reference.reference, {plan}, &reference.reference_v2).at(0);
}

Trajectory ConstantSpeedPlan(double speed_mps, double lateral_m) {
  return PlanFrom([&](double t) { return Pose2{speed_mps * t, lateral_m, 0.0}; });
}

}  // namespace wrft::scoring::testing
