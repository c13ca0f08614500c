// Axis-aligned bounds and strict point-in-polygon for simple rings (a point on the boundary is
// outside, as Shapely's `contains`): shared by the scorer's map index and the renderer's placement.
#pragma once

#include <vector>

#include "core/pose2.h"

namespace wrft {

struct Box2 {
  double min_x, min_y, max_x, max_y;
};

Box2 BoundsOf(const std::vector<Point2>& ring);
// True when p lies strictly inside the ring (even-odd rule); false on the boundary.
bool PointStrictlyInside(const std::vector<Point2>& ring, const Point2& p);

}  // namespace wrft
