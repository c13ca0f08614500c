// The renderer's public surface: MakeRenderer(RendererParams). It rasterises a RenderScene for
// every camera of a rig with OpenGL (OSMesa by default, CPU llvmpipe), giving RGB, metric depth,
// semantic classes and instance ids from one draw (multiple render targets). One renderer, hence
// one GL context, per process and thread: create it once and reuse it. Deterministic: the same
// scene and rig give byte-identical images.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/pose2.h"
#include "render/gl_context.h"
#include "render/render_scene.h"
#include "render/rig.h"

namespace wrft::render {

struct Lighting {
  double sun_azimuth_rad = 0.8;  // from +x, counter-clockwise
  double sun_elevation_rad = 0.9;
  double ambient = 0.45;
  double diffuse = 0.6;
  uint8_t sky_rgb[3] = {135, 180, 225};
};
// Domain randomisation: sun direction, sky colour and light levels drawn from `seed`.
Lighting RandomLighting(uint64_t seed);

struct RenderOptions {
  bool depth = true;     // fill CameraFrame::depth_m
  bool semantic = true;  // fill semantic and instance
  Lighting lighting;
};

struct CameraFrame {
  std::string name;
  int width = 0;
  int height = 0;                  // rows, top first
  std::vector<uint8_t> rgb;        // [height, width, 3]
  std::vector<float> depth_m;      // [height, width] camera-frame z in m; +inf where sky
  std::vector<uint8_t> semantic;   // [height, width] SemanticClass
  std::vector<uint32_t> instance;  // [height, width] 0 for stuff
};

struct Frames {
  std::vector<CameraFrame> cameras;  // rig order, padding applied
  CameraFrame stitched;              // views side by side when the rig stitches (else empty)
};

struct RendererParams {
  GlBackend backend = GlBackend::kOsmesa;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Uploads the static geometry once; it stays on the GL side until replaced.
  virtual void SetStaticScene(const Mesh& static_mesh) = 0;
  // Renders the static scene plus `dynamic_mesh` (agents, lights) from the ego at X_W_ego
  // (rear axle, ground level) for every camera of `rig`.
  virtual Frames Render(const Mesh& dynamic_mesh, const Pose2& X_W_ego, const RigSpec& rig,
                        const RenderOptions& options) = 0;
  virtual std::string Description() const = 0;
};

// Throws std::runtime_error when no GL context can be created.
std::unique_ptr<Renderer> MakeRenderer(const RendererParams& params = {});

}  // namespace wrft::render
