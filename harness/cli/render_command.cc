// Runs the scenario with the route follower to the time asked, renders, writes PNGs.
#include "harness/cli/render_command.h"

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <stdexcept>

#include "harness/eval/frame_images.h"
#include "harness/sim/route_follower.h"
#include "harness/sim/world.h"
#include "render/renderer.h"
#include "scenarios/scenario_loader.h"

namespace wrft::harness {

namespace fs = std::filesystem;

namespace {

scenarios::ScenarioSpec FindScenario(const std::string& name_or_path, const std::string& suite) {
  if (!suite.empty()) return scenarios::FindScenarioInSuite(suite, name_or_path);
  if (fs::exists(name_or_path)) return scenarios::LoadScenarioFile(name_or_path);
  for (const char* shipped : {"navmini", "hard", "smoke"}) {
    for (const scenarios::ScenarioSpec& spec : scenarios::LoadSuite(shipped).scenarios) {
      if (spec.name == name_or_path) return spec;
    }
  }
  throw std::runtime_error("unknown scenario '" + name_or_path +
                           "': not a file and not in navmini, hard or smoke; for another "
                           "suite's scenario add --suite SUITE");
}

}  // namespace

int RunRenderCommand(const RenderCommandOptions& o, std::ostream& out) {
  if (o.out_dir.empty()) throw std::runtime_error("wrft render: --out is required");
  const scenarios::ScenarioSpec scenario = FindScenario(o.scenario, o.suite);
  const render::RigSpec rig = render::LoadRig(o.rig, o.scale);
  std::unique_ptr<World> world = World::Open(scenario, scenario.seed);
  RouteFollower follower(*world, std::max(3.0, scenario.ego.start_speed_mps));
  const int steps = static_cast<int>(std::lround(o.time_s / 0.1));
  for (int i = 0; i < steps; ++i) {
    follower.Advance(*world, 0.1);
    world->Step();
  }
  const WorldSnapshot snap = world->Snapshot();
  std::unique_ptr<render::Renderer> renderer = render::MakeRenderer();
  render::StaticSceneParams static_params;
  static_params.seed = scenario.seed;
  renderer->SetStaticScene(render::BuildStaticMesh(world->map(), static_params));
  std::vector<render::TrafficLightState> lights;
  for (const TrafficLightLink& l : snap.traffic_lights)
    lights.push_back({l.connector_lane_id, l.state});
  const render::Mesh dynamic = render::BuildDynamicMesh(snap.agents, lights, world->map());
  render::RenderOptions options;
  if (o.randomize_lighting) options.lighting = render::RandomLighting(scenario.seed);
  const render::Frames frames = renderer->Render(dynamic, snap.ego.X_W_rear_axle, rig, options);

  fs::create_directories(o.out_dir);
  auto write = [&](const std::string& name, const cv::Mat& image) {
    const std::string path = (fs::path(o.out_dir) / name).string();
    if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
    out << "wrote " << path << "\n";
  };
  std::vector<const render::CameraFrame*> views;
  for (const render::CameraFrame& f : frames.cameras) views.push_back(&f);
  for (const render::CameraFrame& f : frames.cameras) {
    write(f.name + "_rgb.png", RgbImage(f));
    write(f.name + "_depth.png", DepthImage(f));
    write(f.name + "_semantic.png", SemanticImage(f));
  }
  if (rig.stitched) write("stitched_rgb.png", RgbImage(frames.stitched));
  write("mosaic.png", Mosaic(views));
  if (o.bev) {
    const render::Frames top =
        renderer->Render(dynamic, snap.ego.X_W_rear_axle, render::LoadRig("bev"), options);
    write("bev_rgb.png", RgbImage(top.cameras[0]));
  }
  out << scenario.name << " at t = " << snap.time_s << " s, " << snap.agents.size()
      << " agents, rig " << rig.rig.name << " (" << rig.StitchedWidth() << " x "
      << rig.StitchedHeight() << "), " << renderer->Description() << "\n";
  return 0;
}

}  // namespace wrft::harness
