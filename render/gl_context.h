// Offscreen OpenGL context creation, the only place that knows which backend provides GL. OSMesa
// (CPU, llvmpipe) is the default; Mesa dropped OSMesa in 25.1, so an EGL surfaceless backend is to
// be added here as another GlBackend without touching the renderer. One context per process: GL
// state is per thread and llvmpipe is not meant to be shared; create it once and keep it.
#pragma once

#include <memory>
#include <string>

namespace wrft::render {

enum class GlBackend { kOsmesa };

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on the calling thread.
  virtual void MakeCurrent() = 0;
  // GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core ...)".
  virtual std::string RendererString() const = 0;
  virtual std::string VersionString() const = 0;
};

// Creates an OpenGL 3.3+ core-profile context whose default framebuffer is width x height RGBA.
// Throws std::runtime_error naming the backend and the failing call.
std::unique_ptr<GlContext> CreateGlContext(GlBackend backend, int width_px, int height_px);

}  // namespace wrft::render
