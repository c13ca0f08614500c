// GEOS buffer / union for map layers that a source gives only partly.
#include "scoring/map_polygons.h"

#include <geos_c.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <unordered_map>

namespace wrft::scoring {

namespace {

struct GeosContext {
  GEOSContextHandle_t h = GEOS_init_r();
  ~GeosContext() { GEOS_finish_r(h); }
};

struct GeomDeleter {
  GEOSContextHandle_t h;
  void operator()(GEOSGeometry* g) const {
    if (g) GEOSGeom_destroy_r(h, g);
  }
};
using GeomPtr = std::unique_ptr<GEOSGeometry, GeomDeleter>;

GEOSGeometry* LineString(GEOSContextHandle_t h, const std::vector<Point2>& pts) {
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h, pts.size(), 2);
  for (size_t i = 0; i < pts.size(); ++i) GEOSCoordSeq_setXY_r(h, seq, i, pts[i].x, pts[i].y);
  return GEOSGeom_createLineString_r(h, seq);
}

GEOSGeometry* PolygonOf(GEOSContextHandle_t h, const std::vector<Point2>& ring) {
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h, ring.size() + 1, 2);
  for (size_t i = 0; i <= ring.size(); ++i) {
    const Point2& p = ring[i % ring.size()];
    GEOSCoordSeq_setXY_r(h, seq, i, p.x, p.y);
  }
  return GEOSGeom_createPolygon_r(h, GEOSGeom_createLinearRing_r(h, seq), nullptr, 0);
}

// Exterior ring of a polygon, without the closing point.
std::vector<Point2> ExteriorRing(GEOSContextHandle_t h, const GEOSGeometry* polygon) {
  const GEOSGeometry* ring = GEOSGetExteriorRing_r(h, polygon);
  const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(h, ring);
  unsigned int n = 0;
  GEOSCoordSeq_getSize_r(h, seq, &n);
  std::vector<Point2> out;
  for (unsigned int i = 0; i + 1 < n; ++i) {
    double x = 0, y = 0;
    GEOSCoordSeq_getXY_r(h, seq, i, &x, &y);
    out.push_back({x, y});
  }
  return out;
}

// Every polygon piece of a (multi)polygon result, largest first.
std::vector<std::vector<Point2>> AllPolygonRings(GEOSContextHandle_t h, const GEOSGeometry* g) {
  std::vector<std::pair<double, std::vector<Point2>>> pieces;
  const int n = GEOSGetNumGeometries_r(h, g);
  for (int i = 0; i < n; ++i) {
    const GEOSGeometry* part = GEOSGetGeometryN_r(h, g, i);
    if (GEOSGeomTypeId_r(h, part) != GEOS_POLYGON) continue;
    std::vector<Point2> ring = ExteriorRing(h, part);
    const double area = std::abs(RingArea(ring));
    if (ring.size() >= 3 && area >= 1e-9) pieces.push_back({area, std::move(ring)});
  }
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::vector<Point2>> out;
  for (auto& p : pieces) out.push_back(std::move(p.second));
  return out;
}

// The largest polygon of a (multi)polygon result (empty when it has none of non-zero area).
std::vector<Point2> LargestPolygonRing(GEOSContextHandle_t h, const GEOSGeometry* g) {
  std::vector<std::vector<Point2>> all = AllPolygonRings(h, g);
  return all.empty() ? std::vector<Point2>{} : std::move(all.front());
}

// A ring as a valid GEOS polygon. A self-intersecting ring (netconvert writes some junction
// shapes so: 46 of Braunschweig's 205) keeps every lobe; buffering it as it is drops some (up to
// 10 m^2 a network).
GeomPtr ValidPolygonOf(GEOSContextHandle_t h, const std::vector<Point2>& ring) {
  GeomPtr polygon(PolygonOf(h, ring), GeomDeleter{h});
  if (GEOSisValid_r(h, polygon.get()) != 1) {
    // The structure method without collapsed parts: polygons only, no zero-width spikes.
    GEOSMakeValidParams* params = GEOSMakeValidParams_create_r(h);
    GEOSMakeValidParams_setMethod_r(h, params, GEOS_MAKE_VALID_STRUCTURE);
    GEOSMakeValidParams_setKeepCollapsed_r(h, params, 0);
    GEOSGeometry* valid = GEOSMakeValidWithParams_r(h, polygon.get(), params);
    GEOSMakeValidParams_destroy_r(h, params);
    if (valid) polygon.reset(valid);
  }
  return polygon;
}

GEOSGeometry* MitreBuffer(GEOSContextHandle_t h, const GEOSGeometry* g, double distance_m) {
  return GEOSBufferWithStyle_r(h, g, distance_m, 1, GEOSBUF_CAP_FLAT, GEOSBUF_JOIN_MITRE, 5.0);
}

// The union of the valid polygons of `rings` (rings of fewer than 3 points skipped), each grown
// by grow_m first when grow_m > 0; null when there is none.
GeomPtr UnionOf(GEOSContextHandle_t h, const std::vector<std::vector<Point2>>& rings,
                double grow_m) {
  std::vector<GEOSGeometry*> parts;
  for (const std::vector<Point2>& ring : rings) {
    if (ring.size() < 3) continue;
    GeomPtr polygon = ValidPolygonOf(h, ring);
    GEOSGeometry* part = grow_m > 0.0 ? MitreBuffer(h, polygon.get(), grow_m) : polygon.release();
    if (part) parts.push_back(part);
  }
  if (parts.empty()) return GeomPtr(nullptr, GeomDeleter{h});
  GeomPtr collection(
      GEOSGeom_createCollection_r(h, GEOS_GEOMETRYCOLLECTION, parts.data(), parts.size()),
      GeomDeleter{h});
  return GeomPtr(GEOSUnaryUnion_r(h, collection.get()), GeomDeleter{h});
}

std::vector<std::vector<Point2>> UnionRingsWith(GEOSContextHandle_t h,
                                                const std::vector<std::vector<Point2>>& rings) {
  GeomPtr merged = UnionOf(h, rings, kMergeToleranceM);
  return merged ? AllPolygonRings(h, merged.get()) : std::vector<std::vector<Point2>>{};
}

size_t DistinctPoints(const std::vector<Point2>& pts) {
  size_t n = pts.empty() ? 0 : 1;
  for (size_t i = 1; i < pts.size(); ++i) {
    bool seen = false;
    for (size_t j = 0; j < i && !seen; ++j) seen = pts[i].x == pts[j].x && pts[i].y == pts[j].y;
    n += !seen;
  }
  return n;
}

// Removes lanes that have no polygon and no centerline of two distinct points; a link to a
// removed lane is replaced by that lane's own links (so A -> removed -> B becomes A -> B).
void RemoveDegenerateLanes(Map& map, const std::string& source) {
  std::unordered_map<std::string, const Lane*> removed;
  for (const Lane& lane : map.lanes) {
    if (lane.polygon.ring.empty() && DistinctPoints(lane.centerline) < 2) {
      removed[lane.id] = &lane;
    }
  }
  if (removed.empty()) return;
  for (const auto& [id, lane] : removed) {
    std::cerr << "warning: " << source << ": lane '" << id
              << "' has fewer than two distinct shape points (a zero-length connector); skipped"
              << std::endl;
  }
  auto splice = [&](const std::vector<std::string>& ids, bool successors) {
    std::vector<std::string> out;
    std::vector<std::string> todo(ids.rbegin(), ids.rend());
    int guard = 0;
    while (!todo.empty() && ++guard < 10000) {
      const std::string id = todo.back();
      todo.pop_back();
      auto it = removed.find(id);
      if (it == removed.end()) {
        if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
        continue;
      }
      const auto& next = successors ? it->second->successor_ids : it->second->predecessor_ids;
      todo.insert(todo.end(), next.rbegin(), next.rend());
    }
    return out;
  };
  std::vector<Lane> kept;
  for (const Lane& lane : map.lanes) {
    if (removed.count(lane.id)) continue;
    Lane l = lane;
    l.successor_ids = splice(lane.successor_ids, true);
    l.predecessor_ids = splice(lane.predecessor_ids, false);
    kept.push_back(std::move(l));
  }
  map.lanes = std::move(kept);
  for (RoadSegment& seg : map.road_segments) {
    seg.lane_ids.erase(std::remove_if(seg.lane_ids.begin(), seg.lane_ids.end(),
                                      [&](const std::string& id) { return removed.count(id) > 0; }),
                       seg.lane_ids.end());
  }
  map.road_segments.erase(std::remove_if(map.road_segments.begin(), map.road_segments.end(),
                                         [](const RoadSegment& s) {
                                           return s.lane_ids.empty() && s.polygon.ring.empty();
                                         }),
                          map.road_segments.end());
}

void CheckRing(const std::vector<Point2>& ring, const std::string& what) {
  if (ring.size() < 3) {
    throw std::invalid_argument(what + ": polygon has " + std::to_string(ring.size()) +
                                " points, needs at least 3");
  }
  for (const Point2& p : ring) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument(what + ": polygon has a non-finite coordinate");
    }
  }
  if (std::abs(RingArea(ring)) < 1e-9)
    throw std::invalid_argument(what + ": polygon has zero area");
}

}  // namespace

double RingArea(const std::vector<Point2>& ring) {
  double twice = 0.0;
  for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    twice += ring[j].x * ring[i].y - ring[i].x * ring[j].y;
  }
  return 0.5 * twice;
}

std::vector<std::vector<Point2>> UnionRings(const std::vector<std::vector<Point2>>& rings) {
  GeosContext ctx;
  return UnionRingsWith(ctx.h, rings);
}

void CompleteMapPolygons(Map& map, const std::string& source) {
  GeosContext ctx;
  GEOSContextHandle_t h = ctx.h;
  RemoveDegenerateLanes(map, source);
  for (size_t i = 0; i < map.lanes.size(); ++i) {
    Lane& lane = map.lanes[i];
    const std::string what = source + ": map.lanes[" + std::to_string(i) + "] (" + lane.id + ")";
    if (lane.polygon.ring.empty()) {
      if (lane.centerline.size() < 2 || !(lane.width_m > 0.0)) {
        throw std::invalid_argument(what +
                                    ": no polygon, and no centerline of 2+ points with a "
                                    "positive width to build one from");
      }
      GeomPtr line(LineString(h, lane.centerline), GeomDeleter{h});
      GeomPtr buffered(GEOSBufferWithStyle_r(h, line.get(), 0.5 * lane.width_m, 8, GEOSBUF_CAP_FLAT,
                                             GEOSBUF_JOIN_MITRE, 5.0),
                       GeomDeleter{h});
      if (buffered) lane.polygon.ring = LargestPolygonRing(h, buffered.get());
    }
    CheckRing(lane.polygon.ring, what);
  }
  map.IndexLanes();
  std::vector<RoadSegment> extra_pieces;
  for (size_t i = 0; i < map.road_segments.size(); ++i) {
    RoadSegment& seg = map.road_segments[i];
    const std::string what =
        source + ": map.road_segments[" + std::to_string(i) + "] (" + seg.id + ")";
    if (seg.polygon.ring.empty()) {
      std::vector<std::vector<Point2>> lane_rings;
      for (const std::string& lane_id : seg.lane_ids) {
        const Lane* lane = map.FindLane(lane_id);
        if (!lane) throw std::invalid_argument(what + ": unknown lane '" + lane_id + "'");
        lane_rings.push_back(lane->polygon.ring);
      }
      if (lane_rings.empty()) throw std::invalid_argument(what + ": no polygon and no lanes");
      std::vector<std::vector<Point2>> pieces = UnionRingsWith(h, lane_rings);
      if (!pieces.empty()) seg.polygon.ring = pieces.front();
      for (size_t k = 1; k < pieces.size(); ++k) {
        extra_pieces.push_back({seg.id, seg.lane_ids, {pieces[k]}});
      }
    }
    CheckRing(seg.polygon.ring, what);
  }
  map.road_segments.insert(map.road_segments.end(), extra_pieces.begin(), extra_pieces.end());
  for (size_t i = 0; i < map.intersections.size(); ++i) {
    CheckRing(map.intersections[i].polygon.ring, source + ": map.intersections[" +
                                                     std::to_string(i) + "] (" +
                                                     map.intersections[i].id + ")");
  }
  for (size_t i = 0; i < map.car_parks.size(); ++i) {
    CheckRing(map.car_parks[i].polygon.ring,
              source + ": map.car_parks[" + std::to_string(i) + "] (" + map.car_parks[i].id + ")");
  }
}

double CloseDrivableSeams(Map& map, double tolerance_m) {
  if (!(tolerance_m > 0.0)) return 0.0;
  GeosContext ctx;
  GEOSContextHandle_t h = ctx.h;
  std::vector<std::vector<Point2>> rings;
  for (const RoadSegment& s : map.road_segments) rings.push_back(s.polygon.ring);
  for (const Intersection& s : map.intersections) rings.push_back(s.polygon.ring);
  for (const CarPark& s : map.car_parks) rings.push_back(s.polygon.ring);
  GeomPtr drivable = UnionOf(h, rings, 0.0);
  if (!drivable) return 0.0;
  // A morphological closing: grown by the tolerance, then shrunk by it. It fills every gap
  // narrower than twice the tolerance and leaves the outer edges where they were.
  GeomPtr grown(MitreBuffer(h, drivable.get(), tolerance_m), GeomDeleter{h});
  if (!grown) return 0.0;
  GeomPtr closed(MitreBuffer(h, grown.get(), -tolerance_m), GeomDeleter{h});
  if (!closed) return 0.0;
  double closed_m2 = 0.0, drivable_m2 = 0.0;
  GEOSArea_r(h, closed.get(), &closed_m2);
  GEOSArea_r(h, drivable.get(), &drivable_m2);
  for (RoadSegment& seg : map.road_segments) {
    if (seg.polygon.ring.size() < 3) continue;
    GeomPtr own = ValidPolygonOf(h, seg.polygon.ring);
    // Every point of a seam lies within twice the tolerance of either side.
    GeomPtr reach(MitreBuffer(h, own.get(), 2.0 * tolerance_m), GeomDeleter{h});
    if (!reach) continue;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (!GEOSGeom_getExtent_r(h, reach.get(), &x0, &y0, &x1, &y1)) continue;
    GeomPtr near(GEOSClipByRect_r(h, closed.get(), x0, y0, x1, y1), GeomDeleter{h});
    if (!near) continue;
    GeomPtr clipped(GEOSIntersection_r(h, reach.get(), near.get()), GeomDeleter{h});
    if (!clipped) continue;
    GeomPtr with_own(GEOSUnion_r(h, clipped.get(), own.get()), GeomDeleter{h});
    if (!with_own) continue;
    std::vector<Point2> ring = LargestPolygonRing(h, with_own.get());
    if (ring.size() < 3 || std::abs(RingArea(ring)) < std::abs(RingArea(seg.polygon.ring))) {
      continue;
    }
    seg.polygon.ring = std::move(ring);
  }
  return std::max(0.0, closed_m2 - drivable_m2);
}

}  // namespace wrft::scoring
