// Ear-clipping triangulation of a simple polygon (either winding), for road and junction surfaces.
#pragma once

#include <array>
#include <vector>

#include "core/pose2.h"

namespace wrft::render {

// Triangles as index triples into `ring`, counter-clockwise. A degenerate ring gives none.
std::vector<std::array<int, 3>> Triangulate(const std::vector<Point2>& ring);

}  // namespace wrft::render
