// FCL box collision and GEOS containment, run for real.
#include "scoring/geometry_probe.h"

#include <fcl/config.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <geos_c.h>

#include <Eigen/Core>
#include <memory>
#include <string>

namespace wrft::scoring {

namespace {
bool BoxesCollide(double dx_m) {
  auto box_a = std::make_shared<fcl::Boxd>(4.0, 2.0, 1.5);
  auto box_b = std::make_shared<fcl::Boxd>(4.0, 2.0, 1.5);
  fcl::Transform3d X_a = fcl::Transform3d::Identity();
  fcl::Transform3d X_b = fcl::Transform3d::Identity();
  X_b.translation() = fcl::Vector3d(dx_m, 0.5, 0.0);
  fcl::CollisionObjectd a(box_a, X_a), b(box_b, X_b);
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}
}  // namespace

ProbeResult ProbeFcl() {
  ProbeResult r{"fcl", false, ""};
  const bool overlap = BoxesCollide(3.0), apart = BoxesCollide(5.0);
  r.ok = overlap && !apart;
  r.detail = r.ok ? "box-box collision 3 m apart hits, 5 m apart misses"
                  : std::string("box-box collision wrong: overlap=") + (overlap ? "1" : "0") +
                        " apart=" + (apart ? "1" : "0");
  return r;
}

ProbeResult ProbeGeos() {
  ProbeResult r{"geos", false, ""};
  GEOSContextHandle_t ctx = GEOS_init_r();
  if (!ctx) return {"geos", false, "GEOS_init_r failed"};
  GEOSWKTReader* reader = GEOSWKTReader_create_r(ctx);
  GEOSGeometry* square =
      GEOSWKTReader_read_r(ctx, reader, "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0))");
  GEOSGeometry* inside = GEOSWKTReader_read_r(ctx, reader, "POINT(5 5)");
  GEOSGeometry* outside = GEOSWKTReader_read_r(ctx, reader, "POINT(15 5)");
  if (square && inside && outside) {
    const char in = GEOSContains_r(ctx, square, inside);
    const char out = GEOSContains_r(ctx, square, outside);
    r.ok = in == 1 && out == 0;
    r.detail =
        r.ok ? "polygon contains (5,5), not (15,5)" : "polygon containment gave wrong answer";
  } else {
    r.detail = "GEOS could not parse WKT";
  }
  for (GEOSGeometry* g : {square, inside, outside}) {
    if (g) GEOSGeom_destroy_r(ctx, g);
  }
  GEOSWKTReader_destroy_r(ctx, reader);
  GEOS_finish_r(ctx);
  return r;
}

std::vector<ComponentVersion> GeometryVersions() {
  return {
      {"FCL", FCL_VERSION},
      {"GEOS", GEOSversion()},
      {"Eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)}};
}

}  // namespace wrft::scoring
