// `wrft doctor` check of offscreen rendering: a real context, a shader-drawn frame read back.
#pragma once

#include <string>

#include "core/probe.h"

namespace wrft::render {

// Creates an OSMesa context, draws a triangle with a GLSL 3.30 program and reads the frame back.
// On success `detail` holds the GL renderer and version strings.
ProbeResult ProbeOsmesa();

}  // namespace wrft::render

namespace wrft::render {
// "GL_RENDERER, GL_VERSION" of a freshly created OSMesa context, or the reason it failed.
std::string GlRendererDescription();
}  // namespace wrft::render
