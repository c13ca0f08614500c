// GEOS buffer / union for map layers that a source gives only partly.
#include "scoring/map_polygons.h"

#include <geos_c.h>

#include <cmath>
#include <memory>
#include <stdexcept>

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

// The largest polygon of a (multi)polygon result.
std::vector<Point2> LargestPolygonRing(GEOSContextHandle_t h, const GEOSGeometry* g) {
  std::vector<Point2> best;
  double best_area = -1.0;
  const int n = GEOSGetNumGeometries_r(h, g);
  for (int i = 0; i < n; ++i) {
    const GEOSGeometry* part = GEOSGetGeometryN_r(h, g, i);
    if (GEOSGeomTypeId_r(h, part) != GEOS_POLYGON) continue;
    std::vector<Point2> ring = ExteriorRing(h, part);
    const double area = std::abs(RingArea(ring));
    if (area > best_area) {
      best_area = area;
      best = std::move(ring);
    }
  }
  return best;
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

void CompleteMapPolygons(Map& map, const std::string& source) {
  GeosContext ctx;
  GEOSContextHandle_t h = ctx.h;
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
  for (size_t i = 0; i < map.road_segments.size(); ++i) {
    RoadSegment& seg = map.road_segments[i];
    const std::string what =
        source + ": map.road_segments[" + std::to_string(i) + "] (" + seg.id + ")";
    if (seg.polygon.ring.empty()) {
      std::vector<GEOSGeometry*> parts;
      for (const std::string& lane_id : seg.lane_ids) {
        const Lane* lane = map.FindLane(lane_id);
        if (!lane) throw std::invalid_argument(what + ": unknown lane '" + lane_id + "'");
        parts.push_back(PolygonOf(h, lane->polygon.ring));
      }
      if (parts.empty()) throw std::invalid_argument(what + ": no polygon and no lanes");
      GeomPtr collection(
          GEOSGeom_createCollection_r(h, GEOS_GEOMETRYCOLLECTION, parts.data(), parts.size()),
          GeomDeleter{h});
      GeomPtr merged(GEOSUnaryUnion_r(h, collection.get()), GeomDeleter{h});
      if (merged) seg.polygon.ring = LargestPolygonRing(h, merged.get());
    }
    CheckRing(seg.polygon.ring, what);
  }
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

}  // namespace wrft::scoring
