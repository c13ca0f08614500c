// The OSMesa doctor check: compile shaders, draw, glReadPixels, compare colours.
#define GL_GLEXT_PROTOTYPES 1
#include "render/gl_probe.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <exception>
#include <string>

#include "render/gl_context.h"

namespace wrft::render {

namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 position;
void main() { gl_Position = vec4(position, 0.0, 1.0); })";
constexpr const char* kFragmentShader = R"(#version 330 core
out vec4 color;
void main() { color = vec4(1.0, 0.0, 0.0, 1.0); })";

GLuint Compile(GLenum type, const char* source, std::string* log) {
  GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::array<char, 512> buf{};
    glGetShaderInfoLog(shader, buf.size(), nullptr, buf.data());
    *log = buf.data();
    return 0;
  }
  return shader;
}

}  // namespace

ProbeResult ProbeOsmesa() {
  ProbeResult r{"osmesa", false, ""};
  try {
    constexpr int kSize = 64;
    auto ctx = CreateGlContext(GlBackend::kOsmesa, kSize, kSize);
    std::string log;
    GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader, &log);
    GLuint fs = vs ? Compile(GL_FRAGMENT_SHADER, kFragmentShader, &log) : 0;
    if (!vs || !fs) {
      r.detail = "shader compile failed: " + log;
      return r;
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    const float vertices[] = {-0.8f, -0.8f, 0.8f, -0.8f, 0.0f, 0.8f};
    GLuint vao = 0, vbo = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof(vertices), vertices, GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    glViewport(0, 0, kSize, kSize);
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(program);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    std::array<unsigned char, 4> center{}, corner{};
    glReadPixels(kSize / 2, kSize / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, center.data());
    glReadPixels(1, kSize - 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner.data());
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    const bool center_red = center[0] == 255 && center[1] == 0 && center[2] == 0;
    const bool corner_blue = corner[0] == 0 && corner[1] == 0 && corner[2] == 255;
    r.ok = center_red && corner_blue && glGetError() == GL_NO_ERROR;
    r.detail = r.ok ? "rendered and read back a 64x64 frame on " + ctx->RendererString() + ", GL " +
                          ctx->VersionString()
                    : "frame read back with wrong colours (center " + std::to_string(center[0]) +
                          "," + std::to_string(center[1]) + "," + std::to_string(center[2]) + ")";
  } catch (const std::exception& e) {
    r.detail = e.what();
  }
  return r;
}

}  // namespace wrft::render

namespace wrft::render {
std::string GlRendererDescription() {
  try {
    auto ctx = CreateGlContext(GlBackend::kOsmesa, 8, 8);
    return ctx->RendererString() + ", GL " + ctx->VersionString();
  } catch (const std::exception& e) {
    return std::string("unavailable: ") + e.what();
  }
}
}  // namespace wrft::render
