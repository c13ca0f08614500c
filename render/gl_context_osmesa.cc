// OSMesa backend of CreateGlContext: a core-profile context rendering into a CPU buffer.
#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

#include "render/gl_context.h"

namespace wrft::render {

namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(int width_px, int height_px)
      : width_px_(width_px),
        height_px_(height_px),
        buffer_(static_cast<size_t>(width_px) * height_px * 4) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) {
      throw std::runtime_error(
          "OSMesa: OSMesaCreateContextAttribs failed for a 3.3 core context (is libosmesa6 "
          "installed? run scripts/install-deps.sh)");
    }
    MakeCurrent();
  }
  ~OsmesaContext() override { OSMesaDestroyContext(ctx_); }

  void MakeCurrent() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_px_, height_px_)) {
      throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
    }
  }
  std::string RendererString() const override { return GlString(GL_RENDERER); }
  std::string VersionString() const override { return GlString(GL_VERSION); }

 private:
  static std::string GlString(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "unknown";
  }
  int width_px_, height_px_;
  std::vector<unsigned char> buffer_;
  OSMesaContext ctx_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> CreateGlContext(GlBackend backend, int width_px, int height_px) {
  if (width_px <= 0 || height_px <= 0) {
    throw std::invalid_argument("CreateGlContext: width and height must be positive");
  }
  switch (backend) {
    case GlBackend::kOsmesa:
      return std::make_unique<OsmesaContext>(width_px, height_px);
  }
  throw std::invalid_argument("CreateGlContext: unknown backend");
}

}  // namespace wrft::render
