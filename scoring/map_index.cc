// Grid construction (CSR buckets) and point queries.
#include "scoring/map_index.h"

#include <algorithm>
#include <cmath>

namespace wrft::scoring {

PolygonLayer::PolygonLayer(std::vector<std::vector<Point2>> rings, std::vector<int> ids)
    : rings_(std::move(rings)), ids_(std::move(ids)) {
  if (rings_.empty()) return;
  bounds_.reserve(rings_.size());
  Box2 all = BoundsOf(rings_.front());
  double mean_extent = 0.0;
  for (const auto& ring : rings_) {
    const Box2 b = BoundsOf(ring);
    bounds_.push_back(b);
    all = {std::min(all.min_x, b.min_x), std::min(all.min_y, b.min_y), std::max(all.max_x, b.max_x),
           std::max(all.max_y, b.max_y)};
    mean_extent += std::max(b.max_x - b.min_x, b.max_y - b.min_y);
  }
  mean_extent /= rings_.size();
  // Cells about the size of a typical polygon, capped at 1024 x 1024.
  const double span = std::max(all.max_x - all.min_x, all.max_y - all.min_y);
  cell_m_ = std::max({mean_extent, span / 1024.0, 1.0});
  origin_x_ = all.min_x;
  origin_y_ = all.min_y;
  cols_ = static_cast<int>((all.max_x - all.min_x) / cell_m_) + 1;
  rows_ = static_cast<int>((all.max_y - all.min_y) / cell_m_) + 1;
  std::vector<uint32_t> counts(static_cast<size_t>(cols_) * rows_ + 1, 0);
  auto cell_range = [&](const Box2& b, int* i0, int* i1, int* j0, int* j1) {
    *i0 = static_cast<int>((b.min_x - origin_x_) / cell_m_);
    *i1 = static_cast<int>((b.max_x - origin_x_) / cell_m_);
    *j0 = static_cast<int>((b.min_y - origin_y_) / cell_m_);
    *j1 = static_cast<int>((b.max_y - origin_y_) / cell_m_);
  };
  for (const Box2& b : bounds_) {
    int i0, i1, j0, j1;
    cell_range(b, &i0, &i1, &j0, &j1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) ++counts[static_cast<size_t>(j) * cols_ + i + 1];
    }
  }
  for (size_t c = 1; c < counts.size(); ++c) counts[c] += counts[c - 1];
  cell_start_ = counts;
  cell_items_.resize(counts.back());
  std::vector<uint32_t> fill(counts.begin(), counts.end() - 1);
  for (uint32_t k = 0; k < bounds_.size(); ++k) {
    int i0, i1, j0, j1;
    cell_range(bounds_[k], &i0, &i1, &j0, &j1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) cell_items_[fill[static_cast<size_t>(j) * cols_ + i]++] = k;
    }
  }
}

template <typename F>
void PolygonLayer::ForEachCandidate(const Point2& p, F&& f) const {
  if (rings_.empty()) return;
  const double fi = (p.x - origin_x_) / cell_m_, fj = (p.y - origin_y_) / cell_m_;
  if (!(fi >= 0.0 && fj >= 0.0 && fi < cols_ && fj < rows_)) return;
  const size_t cell = static_cast<size_t>(fj) * cols_ + static_cast<size_t>(fi);
  for (uint32_t n = cell_start_[cell]; n < cell_start_[cell + 1]; ++n) {
    const uint32_t k = cell_items_[n];
    const Box2& b = bounds_[k];
    if (p.x <= b.min_x || p.x >= b.max_x || p.y <= b.min_y || p.y >= b.max_y) continue;
    if (PointStrictlyInside(rings_[k], p) && f(k)) return;
  }
}

void PolygonLayer::Containing(const Point2& p, std::vector<int>* out) const {
  ForEachCandidate(p, [&](uint32_t k) {
    if (std::find(out->begin(), out->end(), ids_[k]) == out->end()) out->push_back(ids_[k]);
    return false;
  });
}

bool PolygonLayer::AnyContains(const Point2& p) const {
  bool found = false;
  ForEachCandidate(p, [&](uint32_t) { return found = true; });
  return found;
}

double PolygonLayer::DistanceToNearest(const Point2& p, double max_m) const {
  double best = max_m;
  for (size_t i = 0; i < rings_.size(); ++i) {
    const Box2& b = bounds_[i];
    if (p.x < b.min_x - best || p.x > b.max_x + best || p.y < b.min_y - best ||
        p.y > b.max_y + best) {
      continue;
    }
    const std::vector<Point2>& ring = rings_[i];
    if (PointStrictlyInside(ring, p)) return 0.0;
    for (size_t j = 0, k = ring.size() - 1; j < ring.size(); k = j++) {
      const double dx = ring[j].x - ring[k].x, dy = ring[j].y - ring[k].y;
      const double len2 = dx * dx + dy * dy;
      const double u =
          len2 > 0.0
              ? std::clamp(((p.x - ring[k].x) * dx + (p.y - ring[k].y) * dy) / len2, 0.0, 1.0)
              : 0.0;
      best = std::min(best, std::hypot(p.x - ring[k].x - u * dx, p.y - ring[k].y - u * dy));
    }
  }
  return best;
}

EgoAreaFlags ClassifyEgoArea(const MapIndex& index, const Map& map,
                             const std::array<Point2, 4>& corners) {
  EgoAreaFlags flags;
  std::vector<int> lanes, first_corner_lanes, here;
  for (int c = 0; c < 4; ++c) {
    here.clear();
    index.lanes.Containing(corners[c], &here);
    if (c == 0) first_corner_lanes = here;
    for (int l : here) {
      if (std::find(lanes.begin(), lanes.end(), l) == lanes.end()) lanes.push_back(l);
    }
    if (!index.drivable.AnyContains(corners[c])) flags.non_drivable = true;
  }
  // A single lane polygon holding all four corners.
  bool all_in_one = false;
  for (int l : first_corner_lanes) {
    const std::vector<Point2>& ring = map.lanes[l].polygon.ring;
    all_in_one = all_in_one || (PointStrictlyInside(ring, corners[1]) &&
                                PointStrictlyInside(ring, corners[2]) &&
                                PointStrictlyInside(ring, corners[3]));
  }
  flags.multiple_lanes = lanes.size() > 1 && !all_in_one;
  return flags;
}

MapIndex BuildMapIndex(const Map& map, const Route& route) {
  MapIndex index;
  std::vector<std::vector<Point2>> rings;
  std::vector<int> ids;
  for (size_t i = 0; i < map.lanes.size(); ++i) {
    rings.push_back(map.lanes[i].polygon.ring);
    ids.push_back(static_cast<int>(i));
  }
  index.lanes = PolygonLayer(rings, ids);

  rings.clear();
  ids.clear();
  for (const std::string& lane_id : route.lane_ids) {
    const Lane* lane = map.FindLane(lane_id);
    if (!lane) continue;
    rings.push_back(lane->polygon.ring);
    ids.push_back(static_cast<int>(lane - map.lanes.data()));
  }
  index.route_lanes = PolygonLayer(rings, ids);

  rings.clear();
  ids.clear();
  for (const RoadSegment& s : map.road_segments) rings.push_back(s.polygon.ring);
  for (const Intersection& s : map.intersections) rings.push_back(s.polygon.ring);
  for (const CarPark& s : map.car_parks) rings.push_back(s.polygon.ring);
  for (size_t i = 0; i < rings.size(); ++i) ids.push_back(static_cast<int>(i));
  index.drivable = PolygonLayer(rings, ids);

  rings.clear();
  ids.clear();
  for (size_t i = 0; i < map.intersections.size(); ++i) {
    rings.push_back(map.intersections[i].polygon.ring);
    ids.push_back(static_cast<int>(i));
  }
  index.intersections = PolygonLayer(rings, ids);
  return index;
}

}  // namespace wrft::scoring
