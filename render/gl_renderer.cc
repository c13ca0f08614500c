// OpenGL 3.3 core renderer: one program, static + dynamic vertex buffers, an FBO with two
// colour attachments (RGBA8: colour with the semantic class in alpha; RG32UI: the depth's float
// bits and the instance id); all cameras of a rig drawn side by side into one framebuffer and
// read back once per attachment. A stitched rig's strip is unpacked once, into the stitched
// frame, and each camera's frame is copied from it row by row (docs/rendering.md, "Speed").
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>

#include "core/rigid3.h"
#include "render/renderer.h"

namespace wrft::render {

Lighting RandomLighting(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Lighting l;
  l.sun_azimuth_rad = 2.0 * 3.14159265358979323846 * u(rng);
  l.sun_elevation_rad = 0.25 + 1.0 * u(rng);
  l.ambient = 0.3 + 0.3 * u(rng);
  l.diffuse = 0.4 + 0.4 * u(rng);
  l.sky_rgb[0] = static_cast<uint8_t>(110 + 80 * u(rng));
  l.sky_rgb[1] = static_cast<uint8_t>(150 + 60 * u(rng));
  l.sky_rgb[2] = static_cast<uint8_t>(190 + 50 * u(rng));
  return l;
}

namespace {

// Static geometry further than this is not drawn (a 4 m object there is under 5 px in the
// 256 x 1024 view and under 1.5 px in the tiny one).
constexpr double kDrawDistanceM = 250.0;

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
layout(location = 3) in uint a_semantic;
layout(location = 4) in uint a_instance;
uniform mat4 u_proj;   // camera -> clip
uniform mat4 u_view;   // world -> camera (OpenCV axes)
uniform vec3 u_sun;    // world, unit, towards the sun
uniform float u_ambient;
uniform float u_diffuse;
out vec3 v_color;
out float v_depth;
flat out uint v_semantic;
flat out uint v_instance;
void main() {
  vec4 p_cam = u_view * vec4(a_pos, 1.0);
  gl_Position = u_proj * p_cam;
  float light = u_ambient + u_diffuse * max(dot(a_normal, u_sun), 0.0);
  v_color = min(a_color * light, vec3(1.0));
  v_depth = p_cam.z;
  v_semantic = a_semantic;
  v_instance = a_instance;
})";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_color;
in float v_depth;
flat in uint v_semantic;
flat in uint v_instance;
layout(location = 0) out vec4 o_rgb_semantic;     // alpha: class / 255, exact in 8-bit unorm
layout(location = 1) out uvec2 o_depth_instance;  // (float bits of the depth in m, instance)
void main() {
  o_rgb_semantic = vec4(v_color, float(v_semantic) / 255.0);
  o_depth_instance = uvec2(floatBitsToUint(v_depth), v_instance);
})";

GLuint CompileShader(GLenum type, const char* src) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::array<char, 1024> log{};
    glGetShaderInfoLog(s, log.size(), nullptr, log.data());
    throw std::runtime_error(std::string("renderer: shader compile failed: ") + log.data());
  }
  return s;
}

// Column-major 4x4 for GL.
using Mat4 = std::array<float, 16>;

// Clip from OpenCV camera coordinates for intrinsics K on a width x height image whose rows are
// read back top first: pixel (u, v) centres land exactly where core's ProjectEgoPoint puts them.
Mat4 Projection(const CameraIntrinsics& K, int width, int height, double near_m, double far_m) {
  Mat4 m{};
  m[0] = static_cast<float>(2.0 * K.fx_px / width);
  m[8] = static_cast<float>(2.0 * (K.cx_px + 0.5) / width - 1.0);
  m[5] = static_cast<float>(-2.0 * K.fy_px / height);
  m[9] = static_cast<float>(1.0 - 2.0 * (K.cy_px + 0.5) / height);
  m[10] = static_cast<float>((far_m + near_m) / (far_m - near_m));
  m[14] = static_cast<float>(-2.0 * far_m * near_m / (far_m - near_m));
  m[11] = 1.0f;
  return m;
}

Mat4 ViewMatrix(const Rigid3& X_CW) {
  Mat4 m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[c * 4 + r] = static_cast<float>(X_CW.R(r, c));
  }
  m[12] = static_cast<float>(X_CW.t.x);
  m[13] = static_cast<float>(X_CW.t.y);
  m[14] = static_cast<float>(X_CW.t.z);
  m[15] = 1.0f;
  return m;
}

class GlRenderer final : public Renderer {
 public:
  explicit GlRenderer(const RendererParams& params)
      : context_(CreateGlContext(params.backend, 16, 16)) {
    GLuint vs = CompileShader(GL_VERTEX_SHADER, kVertexShader);
    GLuint fs = CompileShader(GL_FRAGMENT_SHADER, kFragmentShader);
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("renderer: program link failed");
    glDeleteShader(vs);
    glDeleteShader(fs);
    for (int i = 0; i < 2; ++i) {
      glGenVertexArrays(1, &vao_[i]);
      glGenBuffers(1, &vbo_[i]);
      glBindVertexArray(vao_[i]);
      glBindBuffer(GL_ARRAY_BUFFER, vbo_[i]);
      const GLsizei stride = sizeof(Vertex);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<void*>(offsetof(Vertex, x)));
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<void*>(offsetof(Vertex, nx)));
      glVertexAttribPointer(2, 3, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                            reinterpret_cast<void*>(offsetof(Vertex, r)));
      glVertexAttribIPointer(3, 1, GL_UNSIGNED_BYTE, stride,
                             reinterpret_cast<void*>(offsetof(Vertex, semantic)));
      glVertexAttribIPointer(4, 1, GL_UNSIGNED_INT, stride,
                             reinterpret_cast<void*>(offsetof(Vertex, instance)));
      for (int a = 0; a < 5; ++a) glEnableVertexAttribArray(a);
    }
    u_proj_ = glGetUniformLocation(program_, "u_proj");
    u_view_ = glGetUniformLocation(program_, "u_view");
    u_sun_ = glGetUniformLocation(program_, "u_sun");
    u_ambient_ = glGetUniformLocation(program_, "u_ambient");
    u_diffuse_ = glGetUniformLocation(program_, "u_diffuse");
  }

  ~GlRenderer() override {
    context_->MakeCurrent();
    ReleaseTargets();
    glDeleteBuffers(2, vbo_);
    glDeleteVertexArrays(2, vao_);
    glDeleteProgram(program_);
  }

  // Triangles are bucketed by centroid into 40 m cells (vertices reordered cell by cell) so each
  // camera draws only the cells that can be in its field of view.
  void SetStaticScene(const Mesh& mesh) override {
    context_->MakeCurrent();
    constexpr double kCellM = 40.0;
    std::map<std::pair<long, long>, std::vector<size_t>> cells;  // cell -> first vertex of tris
    for (size_t t = 0; t + 2 < mesh.vertices.size(); t += 3) {
      const Vertex* v = &mesh.vertices[t];
      const double cx = (v[0].x + v[1].x + v[2].x) / 3.0, cy = (v[0].y + v[1].y + v[2].y) / 3.0;
      cells[{std::lround(std::floor(cx / kCellM)), std::lround(std::floor(cy / kCellM))}].push_back(
          t);
    }
    std::vector<Vertex> ordered;
    ordered.reserve(mesh.vertices.size());
    chunks_.clear();
    for (const auto& [key, tris] : cells) {
      Chunk c;
      c.first = static_cast<GLint>(ordered.size());
      double lo[3] = {1e30, 1e30, 1e30}, hi[3] = {-1e30, -1e30, -1e30};
      for (size_t t : tris) {
        for (int k = 0; k < 3; ++k) {
          const Vertex& v = mesh.vertices[t + k];
          ordered.push_back(v);
          const double p[3] = {v.x, v.y, v.z};
          for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
        }
      }
      c.count = static_cast<GLsizei>(ordered.size()) - c.first;
      c.center = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
      c.radius =
          0.5 * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                          (hi[2] - lo[2]) * (hi[2] - lo[2]));
      chunks_.push_back(c);
    }
    glBindBuffer(GL_ARRAY_BUFFER, vbo_[0]);
    glBufferData(GL_ARRAY_BUFFER, ordered.size() * sizeof(Vertex), ordered.data(), GL_STATIC_DRAW);
    static_count_ = static_cast<GLsizei>(ordered.size());
    origin_x_m_ = mesh.origin_x_m;
    origin_y_m_ = mesh.origin_y_m;
  }

  Frames Render(const Mesh& dynamic_mesh, const Pose2& X_W_ego, const RigSpec& rig,
                const RenderOptions& options) override {
    context_->MakeCurrent();
    if (!dynamic_mesh.vertices.empty() &&
        (dynamic_mesh.origin_x_m != origin_x_m_ || dynamic_mesh.origin_y_m != origin_y_m_)) {
      throw std::logic_error(
          "Renderer::Render: the dynamic mesh was built about another origin than the static "
          "scene (build both from the same map)");
    }
    const int total_w = rig.StitchedWidth();
    const int body_h = rig.StitchedHeight() - rig.pad_top_px - rig.pad_bottom_px;
    EnsureTargets(total_w, body_h);

    glBindBuffer(GL_ARRAY_BUFFER, vbo_[1]);
    glBufferData(GL_ARRAY_BUFFER, dynamic_mesh.vertices.size() * sizeof(Vertex),
                 dynamic_mesh.vertices.data(), GL_STREAM_DRAW);
    const GLsizei dynamic_count = static_cast<GLsizei>(dynamic_mesh.vertices.size());
    dynamic_chunks_.clear();
    for (const MeshPart& p : dynamic_mesh.parts) {
      dynamic_chunks_.push_back({static_cast<GLint>(p.first), static_cast<GLsizei>(p.count),
                                 Vec3{p.center[0], p.center[1], p.center[2]}, p.radius_m});
    }

    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    const bool extra = options.depth || options.semantic;
    glDrawBuffers(extra ? 2 : 1, buffers);
    const Lighting& L = options.lighting;
    const float sky[4] = {L.sky_rgb[0] / 255.0f, L.sky_rgb[1] / 255.0f, L.sky_rgb[2] / 255.0f,
                          static_cast<float>(SemanticClass::kSky) / 255.0f};
    glViewport(0, 0, total_w, body_h);
    glClearBufferfv(GL_COLOR, 0, sky);
    if (extra) {
      const float inf = std::numeric_limits<float>::infinity();
      GLuint inf_bits = 0;
      std::memcpy(&inf_bits, &inf, sizeof(inf_bits));
      const GLuint depth_instance[4] = {inf_bits, 0, 0, 0};
      glClearBufferuiv(GL_COLOR, 1, depth_instance);
    }
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);  // boxes and polygons are not consistently wound
    glUseProgram(program_);
    const float sun[3] = {
        static_cast<float>(std::cos(L.sun_elevation_rad) * std::cos(L.sun_azimuth_rad)),
        static_cast<float>(std::cos(L.sun_elevation_rad) * std::sin(L.sun_azimuth_rad)),
        static_cast<float>(std::sin(L.sun_elevation_rad))};
    glUniform3fv(u_sun_, 1, sun);
    glUniform1f(u_ambient_, static_cast<float>(L.ambient));
    glUniform1f(u_diffuse_, static_cast<float>(L.diffuse));

    // World pose of the ego at ground level, as a 3D rigid transform.
    Rigid3 X_WE;
    X_WE.R = RotationZ(X_W_ego.yaw_rad);
    X_WE.t = {X_W_ego.x - origin_x_m_, X_W_ego.y - origin_y_m_, 0.0};  // about the mesh origin
    int x0 = 0;
    for (const Camera& cam : rig.rig.cameras) {
      // GL's window origin is bottom-left; rows are flipped on read-back, so a camera whose image
      // is shorter than the buffer sits at the top: rows [body_h - h, body_h).
      glViewport(x0, body_h - cam.height_px, cam.width_px, cam.height_px);
      const Mat4 proj = Projection(cam.K, cam.width_px, cam.height_px, 0.1, 2000.0);
      const Mat4 view = ViewMatrix((X_WE * cam.X_EC).Inverse());
      glUniformMatrix4fv(u_proj_, 1, GL_FALSE, proj.data());
      glUniformMatrix4fv(u_view_, 1, GL_FALSE, view.data());
      const Rigid3 X_WC = X_WE * cam.X_EC;
      if (static_count_ > 0) {
        glBindVertexArray(vao_[0]);
        DrawVisible(chunks_, X_WC, cam);
      }
      if (dynamic_count > 0) {
        glBindVertexArray(vao_[1]);
        if (dynamic_chunks_.empty()) {
          glDrawArrays(GL_TRIANGLES, 0, dynamic_count);
        } else {
          DrawVisible(dynamic_chunks_, X_WC, cam);
        }
      }
      x0 += cam.width_px;
    }
    glFinish();

    // Read back the whole strip once per attachment into buffers kept between frames (fresh
    // multi-MiB vectors every frame cost more in page faults than the read-back itself).
    const size_t strip_px = static_cast<size_t>(total_w) * body_h;
    readback_rgba_.resize(strip_px * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, total_w, body_h, GL_RGBA, GL_UNSIGNED_BYTE, readback_rgba_.data());
    if (extra) {
      readback_depth_instance_.resize(strip_px * 2);
      glReadBuffer(GL_COLOR_ATTACHMENT1);
      glReadPixels(0, 0, total_w, body_h, GL_RG_INTEGER, GL_UNSIGNED_INT,
                   readback_depth_instance_.data());
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    Frames frames;
    const int pad_t = rig.pad_top_px, pad_b = rig.pad_bottom_px;
    // A padded frame of `height` body rows: only the padding rows get the fill values (black,
    // +inf, sky, 0); the body is written by the caller.
    auto padded_frame = [&](const std::string& name, int width, int height) {
      CameraFrame f;
      f.name = name;
      f.width = width;
      f.height = height + pad_t + pad_b;
      const size_t n = static_cast<size_t>(f.width) * f.height;
      const size_t body_begin = static_cast<size_t>(pad_t) * width;
      const size_t body_end = body_begin + static_cast<size_t>(height) * width;
      auto fill_pads = [&](auto& v, auto value) {
        std::fill(v.begin(), v.begin() + body_begin, value);
        std::fill(v.begin() + body_end, v.end(), value);
      };
      f.rgb.resize(n * 3);
      std::fill(f.rgb.begin(), f.rgb.begin() + body_begin * 3, uint8_t{0});
      std::fill(f.rgb.begin() + body_end * 3, f.rgb.end(), uint8_t{0});
      if (options.depth) {
        f.depth_m.resize(n);
        fill_pads(f.depth_m, std::numeric_limits<float>::infinity());
      }
      if (options.semantic) {
        f.semantic.resize(n);
        f.instance.resize(n);
        fill_pads(f.semantic, static_cast<uint8_t>(SemanticClass::kSky));
        fill_pads(f.instance, uint32_t{0});
      }
      return f;
    };
    // Unpacks columns [col0, col0 + width) of the read-back strip into a padded frame.
    auto from_strip = [&](const std::string& name, int col0, int width, int height) {
      CameraFrame f = padded_frame(name, width, height);
      for (int v = 0; v < height; ++v) {
        const size_t src = static_cast<size_t>(body_h - 1 - v) * total_w + col0;  // GL: bottom-up
        const size_t dst = static_cast<size_t>(v + pad_t) * width;
        const uint8_t* rgba = &readback_rgba_[src * 4];
        uint8_t* rgb = &f.rgb[dst * 3];
        for (int u = 0; u < width; ++u) {
          rgb[3 * u] = rgba[4 * u];
          rgb[3 * u + 1] = rgba[4 * u + 1];
          rgb[3 * u + 2] = rgba[4 * u + 2];
        }
        if (!extra) continue;
        const uint32_t* depth_instance = &readback_depth_instance_[src * 2];
        if (options.depth) {
          float* depth = &f.depth_m[dst];
          for (int u = 0; u < width; ++u) std::memcpy(&depth[u], &depth_instance[2 * u], 4);
        }
        if (options.semantic) {
          uint8_t* semantic = &f.semantic[dst];
          uint32_t* instance = &f.instance[dst];
          for (int u = 0; u < width; ++u) {
            semantic[u] = rgba[4 * u + 3];
            instance[u] = depth_instance[2 * u + 1];
          }
        }
      }
      return f;
    };
    // Copies columns [col0, col0 + width) of the first `height` body rows of the stitched frame
    // (the same strip, already unpacked) row by row.
    auto from_stitched = [&](const CameraFrame& st, const std::string& name, int col0, int width,
                             int height) {
      CameraFrame f = padded_frame(name, width, height);
      for (int v = 0; v < height; ++v) {
        const size_t src = static_cast<size_t>(v + pad_t) * st.width + col0;
        const size_t dst = static_cast<size_t>(v + pad_t) * width;
        std::memcpy(&f.rgb[dst * 3], &st.rgb[src * 3], width * 3);
        if (options.depth) {
          std::memcpy(&f.depth_m[dst], &st.depth_m[src], width * sizeof(float));
        }
        if (options.semantic) {
          std::memcpy(&f.semantic[dst], &st.semantic[src], width);
          std::memcpy(&f.instance[dst], &st.instance[src], width * sizeof(uint32_t));
        }
      }
      return f;
    };
    if (rig.stitched) frames.stitched = from_strip(rig.rig.name, 0, total_w, body_h);
    int col = 0;
    for (const Camera& cam : rig.rig.cameras) {
      frames.cameras.push_back(
          rig.stitched ? from_stitched(frames.stitched, cam.name, col, cam.width_px, cam.height_px)
                       : from_strip(cam.name, col, cam.width_px, cam.height_px));
      col += cam.width_px;
    }
    return frames;
  }

  std::string Description() const override {
    return context_->RendererString() + ", GL " + context_->VersionString();
  }

 private:
  struct Chunk {
    GLint first = 0;
    GLsizei count = 0;
    Vec3 center;
    double radius = 0.0;
  };
  // Draws the chunks that can be in the camera's view: not wholly behind it, not outside its
  // horizontal field of view, not beyond the draw distance.
  void DrawVisible(const std::vector<Chunk>& chunks, const Rigid3& X_WC, const Camera& cam) {
    const Vec3 forward{X_WC.R(0, 2), X_WC.R(1, 2), X_WC.R(2, 2)};
    const double half_fov = std::atan(0.5 * cam.width_px / cam.K.fx_px);
    firsts_.clear();
    counts_.clear();
    for (const Chunk& c : chunks) {
      const double dx = c.center.x - X_WC.t.x, dy = c.center.y - X_WC.t.y,
                   dz = c.center.z - X_WC.t.z;
      const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (dist - c.radius > kDrawDistanceM) continue;
      if (dist > c.radius) {
        const double along = (dx * forward.x + dy * forward.y + dz * forward.z) / dist;
        const double margin = std::asin(std::min(1.0, c.radius / dist));
        if (std::acos(std::clamp(along, -1.0, 1.0)) > half_fov + margin + 0.35) continue;
      }
      firsts_.push_back(c.first);
      counts_.push_back(c.count);
    }
    if (!firsts_.empty()) {
      glMultiDrawArrays(GL_TRIANGLES, firsts_.data(), counts_.data(),
                        static_cast<GLsizei>(firsts_.size()));
    }
  }

  void ReleaseTargets() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (depth_rb_) glDeleteRenderbuffers(1, &depth_rb_);
    if (tex_[0]) glDeleteTextures(2, tex_);
    fbo_ = depth_rb_ = 0;
    std::memset(tex_, 0, sizeof(tex_));
  }

  void EnsureTargets(int width, int height) {
    if (width == width_ && height == height_ && fbo_) return;
    ReleaseTargets();
    width_ = width;
    height_ = height;
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glGenTextures(2, tex_);
    const GLenum internal[2] = {GL_RGBA8, GL_RG32UI};
    const GLenum format[2] = {GL_RGBA, GL_RG_INTEGER};
    const GLenum type[2] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_INT};
    for (int i = 0; i < 2; ++i) {
      glBindTexture(GL_TEXTURE_2D, tex_[i]);
      glTexImage2D(GL_TEXTURE_2D, 0, internal[i], width, height, 0, format[i], type[i], nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D, tex_[i], 0);
    }
    glGenRenderbuffers(1, &depth_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("renderer: framebuffer incomplete at " + std::to_string(width) +
                               "x" + std::to_string(height));
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  std::unique_ptr<GlContext> context_;
  std::vector<Chunk> chunks_;
  std::vector<Chunk> dynamic_chunks_;
  std::vector<GLint> firsts_;
  std::vector<GLsizei> counts_;
  std::vector<uint8_t> readback_rgba_;             // the strip as GL returns it, bottom row first
  std::vector<uint32_t> readback_depth_instance_;  // per pixel: depth's float bits, instance
  GLuint program_ = 0;
  GLuint vao_[2] = {0, 0}, vbo_[2] = {0, 0};
  GLsizei static_count_ = 0;
  GLuint fbo_ = 0, depth_rb_ = 0, tex_[2] = {0, 0};
  int width_ = 0, height_ = 0;
  double origin_x_m_ = 0.0, origin_y_m_ = 0.0;  // the static scene's Mesh origin
  GLint u_proj_ = -1, u_view_ = -1, u_sun_ = -1, u_ambient_ = -1, u_diffuse_ = -1;
};

}  // namespace

std::unique_ptr<Renderer> MakeRenderer(const RendererParams& params) {
  return std::make_unique<GlRenderer>(params);
}

}  // namespace wrft::render
