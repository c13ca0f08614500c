// Spatial index over the scorer's map layers: which lane polygons contain a point, whether a point
// is drivable, on an on-route lane, or inside an intersection. A uniform grid of polygon bounding
// boxes keeps a query to the few polygons near the point, so a large map does not make scoring
// slower; containment is exact and strict (a point on a boundary is outside, as in NAVSIM).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/map.h"
#include "core/route.h"
#include "scoring/geometry2.h"

namespace wrft::scoring {

class PolygonLayer {
 public:
  PolygonLayer() = default;
  // Copies the rings; ids[i] is what queries report for rings[i].
  PolygonLayer(std::vector<std::vector<Point2>> rings, std::vector<int> ids);

  // Appends to `out` the ids of polygons strictly containing p (each at most once).
  void Containing(const Point2& p, std::vector<int>* out) const;
  bool AnyContains(const Point2& p) const;
  // Distance (m) from p to the nearest polygon of the layer (0 inside one), or max_m when none is
  // nearer than max_m.
  double DistanceToNearest(const Point2& p, double max_m) const;
  size_t size() const { return rings_.size(); }

 private:
  template <typename F>
  void ForEachCandidate(const Point2& p, F&& f) const;

  std::vector<std::vector<Point2>> rings_;
  std::vector<Box2> bounds_;
  std::vector<int> ids_;
  // Grid: cell (i, j) lists polygons whose bounds overlap it.
  double origin_x_ = 0.0, origin_y_ = 0.0, cell_m_ = 1.0;
  int cols_ = 0, rows_ = 0;
  std::vector<uint32_t> cell_start_;  // CSR layout, cols_ * rows_ + 1 entries
  std::vector<uint32_t> cell_items_;
};

struct MapIndex {
  PolygonLayer lanes;          // every lane and lane connector; id = index into map.lanes
  PolygonLayer drivable;       // road segments, intersections, car parks
  PolygonLayer route_lanes;    // on-route lanes; id = index into map.lanes
  PolygonLayer intersections;  // junction shapes
};

// NAVSIM's ego-area flags of one ego box (corners FL, RL, RR, FR; docs/scoring.md):
// MULTIPLE_LANES when more than one lane polygon holds a corner and no single lane holds all four,
// NON_DRIVABLE when a corner lies in no drivable polygon.
struct EgoAreaFlags {
  bool multiple_lanes = false;
  bool non_drivable = false;
};
EgoAreaFlags ClassifyEgoArea(const MapIndex& index, const Map& map,
                             const std::array<Point2, 4>& corners);

// `map` must have its polygons complete (CompleteMapPolygons). Route lanes unknown to the map are
// skipped (the scene loader reports them).
MapIndex BuildMapIndex(const Map& map, const Route& route);

}  // namespace wrft::scoring
