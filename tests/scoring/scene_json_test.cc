// Scene / plan JSON: round trip, and each bad input's error names the file and the JSON path.
#include "scoring/scene_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "tests/scoring/scene_builder.h"

namespace wrft::scoring {
namespace {

using ::testing::HasSubstr;

std::string ValidSceneJson() {
  ScoringScene scene = testing::StraightRoadScene(10.0);
  scene.agents.push_back(
      testing::ConstantVelocityAgent("car1", AgentClass::kCar, {30.0, -1.75, 0.0}, {5.0, 0.0}));
  return SceneToJson(scene);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseSceneJson(text, "bad.json");
  } catch (const SceneFormatError& e) {
    return e.what();
  }
  return "no error";
}

std::string Mutated(void (*mutate)(nlohmann::json&)) {
  nlohmann::json j = nlohmann::json::parse(ValidSceneJson());
  mutate(j);
  return j.dump();
}

TEST(SceneJson, RoundTrip) {
  const ScoringScene a = ParseSceneJson(ValidSceneJson(), "a.json");
  EXPECT_EQ(a.map.lanes.size(), 2u);
  EXPECT_EQ(a.route.lane_ids.size(), 2u);
  ASSERT_EQ(a.agents.size(), 1u);
  EXPECT_EQ(a.agents[0].steps.size(), 51u);
  EXPECT_DOUBLE_EQ(a.ego.velocity_body_mps.x, 10.0);
  const ScoringScene b = ParseSceneJson(SceneToJson(a), "b.json");
  EXPECT_EQ(SceneToJson(a), SceneToJson(b));
}

TEST(SceneJson, MissingLanePolygonIsBuiltFromCenterline) {
  const ScoringScene s = ParseSceneJson(Mutated([](nlohmann::json& j) {
                                          j["map"]["lanes"][0].erase("polygon");
                                          j["map"]["road_segments"][0]["polygon"] =
                                              nlohmann::json::array();
                                        }),
                                        "x.json");
  // Centerline (-50, -1.75) .. (300, -1.75) buffered by 1.75 m with flat ends: 350 x 3.5 m.
  double min_y = 1e9, max_y = -1e9;
  for (const Point2& p : s.map.lanes[0].polygon.ring) {
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  EXPECT_NEAR(min_y, -3.5, 1e-9);
  EXPECT_NEAR(max_y, 0.0, 1e-9);
  EXPECT_GE(s.map.road_segments[0].polygon.ring.size(), 4u);
}

TEST(SceneJson, MalformedJsonNamesTheFile) {
  EXPECT_THAT(ErrorOf("{\"map\": "), HasSubstr("bad.json: not valid JSON"));
}

TEST(SceneJson, HugeCoordinatesAndNumberOverflowAreClearErrors) {
  // 1.797e308 used to reach GEOS's buffer and crash; 1e400 does not fit a double at all.
  EXPECT_THAT(ErrorOf(Mutated([](nlohmann::json& j) { j["map"]["lanes"][0]["centerline"][0][0] = 1.797e308; })),
              HasSubstr("map.lanes[0].centerline[0][0]: must be within +-1e7"));
  EXPECT_THAT(ErrorOf(Mutated([](nlohmann::json& j) { j["ego"]["x"] = -2e7; })),
              HasSubstr("ego.x: must be within +-1e7"));
  EXPECT_THAT(ErrorOf("{\"token\": 1e400}"), HasSubstr("bad.json: not valid JSON"));
}

TEST(SceneJson, MissingFieldNamesThePath) {
  EXPECT_THAT(ErrorOf(Mutated([](nlohmann::json& j) { j["map"]["lanes"][1].erase("centerline"); })),
              HasSubstr("bad.json: map.lanes[1].centerline: missing"));
  EXPECT_THAT(ErrorOf(Mutated([](nlohmann::json& j) { j.erase("ego"); })),
              HasSubstr("bad.json: ego: missing"));
}

TEST(SceneJson, WrongTypeNamesPathAndExpectation) {
  EXPECT_THAT(ErrorOf(Mutated([](nlohmann::json& j) { j["map"]["lanes"][0]["width"] = "wide"; })),
              HasSubstr("bad.json: map.lanes[0].width: expected a number, got string"));
  EXPECT_THAT(ErrorOf(Mutated([](nlohmann::json& j) { j["agents"][0]["future"][3]["x"] = true; })),
              HasSubstr("agents[0].future[3].x: expected a number"));
  EXPECT_THAT(ErrorOf(Mutated([](nlohmann::json& j) { j["agents"][0]["class"] = "tram"; })),
              HasSubstr("agents[0].class: unknown agent class 'tram'"));
}

TEST(SceneJson, ZeroAreaAgentIsAnError) {
  EXPECT_THAT(ErrorOf(Mutated([](nlohmann::json& j) { j["agents"][0]["width"] = 0.0; })),
              HasSubstr("agents[0]: agent polygon has zero area"));
}

TEST(SceneJson, ZeroAreaLanePolygonIsAnError) {
  EXPECT_THAT(ErrorOf(Mutated([](nlohmann::json& j) {
                j["map"]["lanes"][0]["polygon"] = {{0, 0}, {10, 0}, {20, 0}};
              })),
              HasSubstr("map.lanes[0] (road_0): polygon has zero area"));
}

TEST(SceneJson, EmptyMapIsAnError) {
  EXPECT_THAT(
      ErrorOf(Mutated([](nlohmann::json& j) { j["map"]["lanes"] = nlohmann::json::array(); })),
      HasSubstr("map.lanes: the map has no lanes"));
}

TEST(SceneJson, RouteWithoutLanesIsAnError) {
  EXPECT_THAT(
      ErrorOf(Mutated([](nlohmann::json& j) { j["route"]["lanes"] = nlohmann::json::array(); })),
      HasSubstr("route.lanes: the route has no lanes"));
  EXPECT_THAT(ErrorOf(Mutated([](nlohmann::json& j) { j["route"]["lanes"][0] = "nowhere"; })),
              HasSubstr("route.lanes[0]: unknown lane 'nowhere'"));
}

TEST(SceneJson, MissingFileIsAnError) {
  try {
    LoadSceneFile("/nonexistent/scene.json");
    FAIL();
  } catch (const SceneFormatError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/scene.json: cannot open"));
  }
}

TEST(TrajectoryJson, PosesAndNullAsNaN) {
  const Trajectory t =
      ParseTrajectoryJson(R"({"poses": [[1, 0, 0], [2, null, 0]], "interval": 0.5})", "plan.json");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[1].t_s, 1.0);
  EXPECT_TRUE(std::isnan(t[1].x_m) == false);
  EXPECT_TRUE(std::isnan(t[1].y_m));
  EXPECT_THAT(t.Validate(), HasSubstr("pose 1 field y is not finite"));
}

TEST(TrajectoryJson, BadRowsNameTheLine) {
  try {
    ParseTrajectoryJsonLines("{\"poses\": [[1, 0, 0]]}\n\n{\"poses\": [[1, 0]]}\n", "plans.jsonl");
    FAIL();
  } catch (const SceneFormatError& e) {
    EXPECT_THAT(e.what(), HasSubstr("plans.jsonl:3: poses[0]: expected [x, y, yaw]"));
  }
  try {
    ParseTrajectoryJson("{\"poses\": [[NaN, 0, 0]]}", "plan.json");
    FAIL();
  } catch (const SceneFormatError& e) {
    EXPECT_THAT(e.what(), HasSubstr("write a non-finite value as null"));
  }
}

}  // namespace
}  // namespace wrft::scoring
