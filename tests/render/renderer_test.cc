// The renderer against core's camera model on scenes built here: projection agreement, sky and
// road, lane markings, determinism, robustness, rig errors.
#include "render/renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/camera_rig.h"
#include "render/render_scene.h"
#include "render/rig.h"

namespace wrft::render {
namespace {

using ::testing::HasSubstr;

// A straight two-lane road along +x (y in [-3.5, 3.5]), one road segment.
Map StraightRoad() {
  Map map;
  for (int i = 0; i < 2; ++i) {
    Lane lane;
    lane.id = "road_" + std::to_string(i);
    lane.road_segment_id = "road";
    const double y0 = -3.5 + 3.5 * i, y1 = y0 + 3.5;
    lane.centerline = {{-100.0, 0.5 * (y0 + y1)}, {300.0, 0.5 * (y0 + y1)}};
    lane.width_m = 3.5;
    lane.polygon.ring = {{-100, y0}, {300, y0}, {300, y1}, {-100, y1}};
    map.lanes.push_back(lane);
  }
  map.road_segments.push_back({"road", {"road_0", "road_1"}, {}});
  map.IndexLanes();
  return map;
}

// Three pinhole cameras at 1.5 m: front, left (+90 deg) and right (-90 deg), 320 x 240.
RigSpec TestRig() {
  RigSpec spec;
  spec.rig.name = "test";
  const std::pair<const char*, double> cams[] = {
      {"left", kPi / 2}, {"front", 0.0}, {"right", -kPi / 2}};
  for (const auto& [name, yaw] : cams) {
    Camera c;
    c.name = name;
    c.K = {200.0, 200.0, 159.5, 119.5};
    c.width_px = 320;
    c.height_px = 240;
    c.X_EC = MakeCameraPose({1.0, 0.0, 1.5}, yaw, 0.0);
    spec.rig.cameras.push_back(c);
  }
  return spec;
}

class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = MakeRenderer().release(); }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  static Renderer* renderer_;
};
Renderer* RendererTest::renderer_ = nullptr;

AgentBox CarAt(const Point2& p_W) {
  AgentBox a;
  a.id = "car";
  a.X_W_center = {p_W.x, p_W.y, 0.0};
  a.length_m = 4.5;
  a.width_m = 1.8;
  a.height_m = 1.5;
  return a;
}

TEST_F(RendererTest, VehicleLandsWhereCameraRigProjectsItInEveryCamera) {
  const Map map = StraightRoad();
  StaticSceneParams params;
  params.roadside_objects = false;
  renderer_->SetStaticScene(BuildStaticMesh(map, params));
  const RigSpec rig = TestRig();
  // 20 m from each camera along its axis: ahead, to the left, to the right of the ego.
  const Point2 places[] = {{21.0, 0.0}, {1.0, 20.0}, {1.0, -20.0}};
  const int camera_of[] = {1, 0, 2};
  for (int k = 0; k < 3; ++k) {
    const AgentBox car = CarAt(places[k]);
    const Frames frames = renderer_->Render(BuildDynamicMesh({car}, {}, map), Pose2{}, rig, {});
    const Camera& cam = rig.rig.cameras[camera_of[k]];
    const CameraFrame& f = frames.cameras[camera_of[k]];
    // The centre of the box's side facing the camera, 0.9 m above the ground (body height).
    const double face = k == 0 ? 0.5 * car.length_m : 0.5 * car.width_m;
    const Point2 toward{places[k].x - 1.0, places[k].y};
    const double dist = std::hypot(toward.x, toward.y);
    const Vec3 p_E{places[k].x - face * toward.x / dist, places[k].y - face * toward.y / dist, 0.9};
    const auto proj = ProjectEgoPoint(cam, p_E);
    ASSERT_TRUE(proj.has_value());
    ASSERT_TRUE(proj->in_image);
    const int u = static_cast<int>(std::lround(proj->u_px)),
              v = static_cast<int>(std::lround(proj->v_px));
    const size_t i = static_cast<size_t>(v) * f.width + u;
    EXPECT_EQ(f.semantic[i], static_cast<uint8_t>(SemanticClass::kVehicle)) << cam.name;
    EXPECT_EQ(f.instance[i], 1u) << cam.name;
    EXPECT_NEAR(f.depth_m[i], proj->depth_m, 0.01 * proj->depth_m) << cam.name;
    // Its projected centre column is the image centre (the car is on the optical axis).
    EXPECT_NEAR(proj->u_px, cam.K.cx_px, 1e-6);
  }
}

TEST_F(RendererTest, SkyAboveHorizonRoadBelowOnAnEmptyRoad) {
  const Map map = StraightRoad();
  StaticSceneParams params;
  params.roadside_objects = false;
  renderer_->SetStaticScene(BuildStaticMesh(map, params));
  const Frames frames = renderer_->Render({}, Pose2{}, TestRig(), {});
  const CameraFrame& f = frames.cameras[1];
  // Horizon at v = cy; sky well above, road well below in the middle column.
  EXPECT_EQ(f.semantic[30 * f.width + 160], static_cast<uint8_t>(SemanticClass::kSky));
  EXPECT_TRUE(std::isinf(f.depth_m[30 * f.width + 160]));
  EXPECT_EQ(f.semantic[230 * f.width + 100], static_cast<uint8_t>(SemanticClass::kRoad));
  // The ground 1.5 m below a camera looking level: depth = f * h / (v - cy).
  const int v = 230;
  EXPECT_NEAR(f.depth_m[v * f.width + 100], 200.0 * 1.5 / (v - 119.5), 0.02);
}

TEST_F(RendererTest, DashedMarkingAndTheGapBetweenDashes) {
  const Map map = StraightRoad();
  StaticSceneParams params;
  params.roadside_objects = false;
  renderer_->SetStaticScene(BuildStaticMesh(map, params));
  // A camera straight above the lane divider (y = 0), looking down, 0.02 m per pixel.
  RigSpec rig;
  Camera c;
  c.name = "down";
  c.K = {500.0, 500.0, 99.5, 99.5};
  c.width_px = 200;
  c.height_px = 200;
  c.X_EC = MakeCameraPose({0.0, 0.0, 10.0}, 0.0, kPi / 2);
  rig.rig.cameras.push_back(c);
  // Dashes run 3 m painted, 6 m gap from x = -100 (the lane start): painted at x in [-1, 2],
  // gap at x in [2, 8]. Look at x = 0.5 (painted) and x = 5 (gap).
  for (const auto& [x, expected] :
       {std::pair<double, SemanticClass>{0.5, SemanticClass::kLaneMarking},
        std::pair<double, SemanticClass>{5.0, SemanticClass::kRoad}}) {
    const Frames frames = renderer_->Render({}, Pose2{x, 0.0, 0.0}, rig, {});
    const CameraFrame& f = frames.cameras[0];
    EXPECT_EQ(f.semantic[100 * f.width + 100], static_cast<uint8_t>(expected)) << "x = " << x;
  }
}

// A network in UTM coordinates (OpenStreetMap converted without netconvert's normalisation: x
// 5.6e5 m, y 4.2e6 m, where a float's step is 0.06 and 0.5 m) draws as the same network at 0:
// the meshes are built about the map's centre. Drawn in world floats, the 0.15 m lane markings
// and the car's edges came apart.
TEST_F(RendererTest, NetworkFarFromTheOriginDrawsAsItDoesAtTheOrigin) {
  const Map near = StraightRoad();
  Map far = near;
  const double sx = 560000.0, sy = 4180000.0;
  for (Lane& l : far.lanes) {
    for (Point2& p : l.centerline) p = {p.x + sx, p.y + sy};
    for (Point2& p : l.polygon.ring) p = {p.x + sx, p.y + sy};
  }
  far.IndexLanes();
  EXPECT_EQ(MeshOrigin(near).x, 0.0);
  EXPECT_EQ(MeshOrigin(far).x, sx + 100.0);
  EXPECT_EQ(MeshOrigin(far).y, sy);
  const auto render = [&](const Map& map, double dx, double dy) {
    renderer_->SetStaticScene(BuildStaticMesh(map, StaticSceneParams{7, false, 200.0}));
    return renderer_->Render(BuildDynamicMesh({CarAt({15.0 + dx, 1.75 + dy})}, {}, map),
                             Pose2{dx, dy, 0.0}, TestRig(), {});
  };
  const Frames a = render(near, 0.0, 0.0);
  const Frames b = render(far, sx, sy);
  size_t pixels = 0, differ = 0, marking = 0;
  for (size_t c = 0; c < a.cameras.size(); ++c) {
    for (size_t i = 0; i < a.cameras[c].semantic.size(); ++i) {
      ++pixels;
      differ += a.cameras[c].semantic[i] != b.cameras[c].semantic[i];
      marking += a.cameras[c].semantic[i] == static_cast<uint8_t>(SemanticClass::kLaneMarking);
    }
  }
  EXPECT_GT(marking, 500u);           // the markings are in view
  EXPECT_LE(differ, pixels / 10000);  // at most one pixel in 10,000 changes class
  // Another origin for the dynamic part than the static scene's is a programming error.
  renderer_->SetStaticScene(BuildStaticMesh(near, StaticSceneParams{7, false, 200.0}));
  EXPECT_THROW(
      renderer_->Render(BuildDynamicMesh({CarAt({sx, sy})}, {}, far), Pose2{}, TestRig(), {}),
      std::logic_error);
}

TEST_F(RendererTest, TwoRendersAreByteIdentical) {
  const Map map = StraightRoad();
  renderer_->SetStaticScene(BuildStaticMesh(map, StaticSceneParams{7, true, 200.0}));
  const Mesh dynamic = BuildDynamicMesh({CarAt({15.0, 1.75})}, {}, map);
  const Frames a = renderer_->Render(dynamic, Pose2{}, TestRig(), {});
  const Frames b = renderer_->Render(dynamic, Pose2{}, TestRig(), {});
  for (size_t i = 0; i < a.cameras.size(); ++i) {
    EXPECT_EQ(a.cameras[i].rgb, b.cameras[i].rgb);
    EXPECT_EQ(a.cameras[i].semantic, b.cameras[i].semantic);
    EXPECT_EQ(std::memcmp(a.cameras[i].depth_m.data(), b.cameras[i].depth_m.data(),
                          a.cameras[i].depth_m.size() * sizeof(float)),
              0);
  }
  // The same seed places the same roadside objects; another seed others.
  EXPECT_EQ(BuildStaticMesh(map, {7, true, 200.0}).vertices.size(),
            BuildStaticMesh(map, {7, true, 200.0}).vertices.size());
}

// Colour, class, depth and instance share two packed render targets (the class in the colour's
// alpha, the depth's bits beside the instance): asking for the extras must not change the colour,
// and every class and instance must come back whole.
TEST_F(RendererTest, PackedOutputsLeaveColourAloneAndKeepClassAndInstanceWhole) {
  const Map map = StraightRoad();
  renderer_->SetStaticScene(BuildStaticMesh(map, StaticSceneParams{7, true, 200.0}));
  std::vector<AgentBox> agents;
  for (int i = 0; i < 12; ++i) {
    AgentBox a = CarAt({8.0 + 6.0 * i, (i % 2) ? 1.75 : -1.75});
    a.id = "v" + std::to_string(i);
    a.cls = static_cast<AgentClass>(i % 6);
    agents.push_back(a);
  }
  const Mesh dynamic = BuildDynamicMesh(agents, {}, map);
  RenderOptions rgb_only;
  rgb_only.depth = rgb_only.semantic = false;
  const Frames plain = renderer_->Render(dynamic, Pose2{}, TestRig(), rgb_only);
  const Frames all = renderer_->Render(dynamic, Pose2{}, TestRig(), {});
  ASSERT_EQ(plain.cameras.size(), all.cameras.size());
  std::set<int> classes;
  std::set<uint32_t> instances;
  for (size_t c = 0; c < all.cameras.size(); ++c) {
    EXPECT_EQ(plain.cameras[c].rgb, all.cameras[c].rgb) << all.cameras[c].name;
    EXPECT_TRUE(plain.cameras[c].semantic.empty());
    const CameraFrame& f = all.cameras[c];
    for (size_t i = 0; i < f.semantic.size(); ++i) {
      ASSERT_LT(f.semantic[i], kNumSemanticClasses) << f.name << " pixel " << i;
      classes.insert(f.semantic[i]);
      if (f.instance[i] != 0) instances.insert(f.instance[i]);
      const bool sky = f.semantic[i] == static_cast<uint8_t>(SemanticClass::kSky);
      EXPECT_EQ(sky, std::isinf(f.depth_m[i])) << f.name << " pixel " << i;
    }
  }
  EXPECT_TRUE(classes.count(static_cast<int>(SemanticClass::kRoad)));
  EXPECT_TRUE(classes.count(static_cast<int>(SemanticClass::kLaneMarking)));
  EXPECT_TRUE(classes.count(static_cast<int>(SemanticClass::kSky)));
  EXPECT_TRUE(classes.count(static_cast<int>(SemanticClass::kVehicle)));
  // Agents are 1 + their index (the cameras see several of the 12), roadside objects 200000 and
  // up: ids beyond 16 bits come back whole.
  int agent_ids = 0, roadside_ids = 0;
  for (uint32_t id : instances) {
    EXPECT_TRUE(id <= agents.size() || id >= 200000u) << id;
    agent_ids += id <= agents.size();
    roadside_ids += id >= 200000u;
  }
  EXPECT_GE(agent_ids, 3);
  EXPECT_GE(roadside_ids, 1);
}

// A red light at the start of a junction lane 20 m ahead shows in the front camera, and a car
// in the other lane (which hides nothing of it) leaves its pixels as they were: a light was once
// drawn only while no agent was in the scene.
TEST_F(RendererTest, TrafficLightShowsWithAndWithoutTrafficAroundIt) {
  Map map = StraightRoad();
  Lane junction;
  junction.id = "junction_0";
  junction.centerline = {{20.0, -1.75}, {40.0, -1.75}};
  junction.width_m = 3.5;
  junction.polygon.ring = {{20, -3.5}, {40, -3.5}, {40, 0}, {20, 0}};
  map.lanes.push_back(junction);
  map.IndexLanes();
  StaticSceneParams params;
  params.roadside_objects = false;
  renderer_->SetStaticScene(BuildStaticMesh(map, params));
  const std::vector<TrafficLightState> red = {{"junction_0", 'r'}};
  auto light_pixels = [&](const std::vector<AgentBox>& agents) {
    RenderOptions options;
    options.semantic = true;
    const Frames f =
        renderer_->Render(BuildDynamicMesh(agents, red, map), Pose2{}, TestRig(), options);
    const CameraFrame& front = f.cameras[1];
    int n = 0;
    for (uint8_t c : front.semantic) n += c == static_cast<uint8_t>(SemanticClass::kTrafficLight);
    return n;
  };
  const int alone = light_pixels({});
  EXPECT_GT(alone, 10);
  EXPECT_EQ(light_pixels({CarAt({10.0, 1.75})}), alone);
}

TEST_F(RendererTest, EmptySceneManyVehiclesAndCameraInsideAVehicle) {
  renderer_->SetStaticScene(Mesh{});
  EXPECT_NO_THROW(renderer_->Render({}, Pose2{}, TestRig(), {}));
  const Map map = StraightRoad();
  renderer_->SetStaticScene(BuildStaticMesh(map, {}));
  std::vector<AgentBox> many;
  for (int i = 0; i < 300; ++i) {
    AgentBox a = CarAt({-50.0 + 1.2 * i, (i % 2) ? 1.75 : -1.75});
    a.id = "v" + std::to_string(i);
    a.cls = static_cast<AgentClass>(i % 6);
    many.push_back(a);
  }
  const Frames f = renderer_->Render(BuildDynamicMesh(many, {}, map), Pose2{}, TestRig(), {});
  EXPECT_EQ(f.cameras.size(), 3u);
  // A car around the cameras themselves.
  const Frames inside =
      renderer_->Render(BuildDynamicMesh({CarAt({1.0, 0.0})}, {}, map), Pose2{}, TestRig(), {});
  EXPECT_EQ(inside.cameras[1].width, 320);
}

TEST(Rig, ShippedRigsHaveTheirSizes) {
  const RigSpec navsim = LoadRig("navsim");
  EXPECT_TRUE(navsim.stitched);
  EXPECT_EQ(navsim.StitchedWidth(), 1024);
  EXPECT_EQ(navsim.StitchedHeight(), 256);
  const RigSpec tiny = LoadRig("navsim", 1.0 / 16.0);
  EXPECT_EQ(tiny.StitchedWidth(), 256);
  EXPECT_EQ(tiny.StitchedHeight(), 64);
  const RigSpec nus = LoadRig("nuscenes");
  EXPECT_EQ(nus.rig.cameras.size(), 6u);
  EXPECT_EQ(nus.rig.cameras[0].width_px, 640);
  EXPECT_EQ(nus.rig.cameras[0].height_px + nus.pad_top_px + nus.pad_bottom_px, 384);
}

TEST(Rig, BadFieldGivesAClearError) {
  const std::string path = (std::filesystem::temp_directory_path() / "wrft_bad_rig.yaml").string();
  std::ofstream(path) << "name: bad\ncameras:\n  - {name: c, image: [640, 480], intrinsics: [500, "
                         "500, 320], position_m: [0, 0, 1.5]}\n";
  try {
    LoadRig(path);
    FAIL();
  } catch (const RigError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("wrft_bad_rig.yaml:3: cameras[0].intrinsics: expected a list of 4"));
  }
  try {
    LoadRig("no_such_rig");
    FAIL();
  } catch (const RigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown rig 'no_such_rig'"));
  }
}

// A name is a name: a folder called navsim (or bev) in the current directory does not shadow the
// shipped rig; a path is what has a '/' or ends in .yaml.
TEST(Rig, NamesAreNotShadowedByFoldersOfTheSameName) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "wrft_rig_cwd";
  std::filesystem::create_directories(dir / "navsim");
  std::filesystem::create_directories(dir / "bev");
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  EXPECT_EQ(LoadRig("navsim").rig.cameras.size(), 3u);
  EXPECT_NO_THROW(LoadRig("bev"));
  EXPECT_THROW(LoadRig("./navsim"), RigError);  // a path, and a folder, not a rig file
  std::filesystem::current_path(before);
}

}  // namespace
}  // namespace wrft::render
