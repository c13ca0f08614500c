// Exact 2D predicates the scorer needs per step: strict point-in-polygon (a point on the boundary
// is outside, as Shapely's `contains`) and segment / convex-polygon intersection.
#pragma once

#include <array>
#include <vector>

#include "core/polygon2.h"
#include "core/pose2.h"
#include "scoring/vehicle_params.h"

namespace wrft::scoring {

using ::wrft::BoundsOf;
using ::wrft::Box2;
using ::wrft::PointStrictlyInside;

// Distance from p to the closed segment a-b (to a when a == b).
double PointSegmentDistance(const Point2& p, const Point2& a, const Point2& b);
// Closed segments a-b and c-d share a point.
bool SegmentsIntersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
// Segment a-b and the convex quadrilateral `quad` (either winding) share a point.
bool SegmentIntersectsQuad(const Point2& a, const Point2& b, const std::array<Point2, 4>& quad);
// Two convex quadrilaterals (corners in order) overlap, touching included (separating axes).
bool QuadsOverlap(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b);
// The convex quadrilateral and a simple polygon (any winding) share a point, touching included.
bool QuadTouchesRing(const std::array<Point2, 4>& quad, const std::vector<Point2>& ring);
// Shortest distance between two convex quadrilaterals (corners in order), 0 where they overlap
// or touch: Shapely's `distance` between the two boxes.
double QuadsDistance(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b);
// Shortest distance between the convex quadrilateral and the area of a simple polygon (any
// winding), 0 where they share a point.
double QuadRingDistance(const std::array<Point2, 4>& quad, const std::vector<Point2>& ring);
// Every corner of the quadrilateral lies inside the polygon or on its boundary and no vertex of
// the polygon lies strictly inside the quad: Shapely's `within` for a convex quad in a simple
// polygon, except that a notch of the polygon cutting through the quad between its corners,
// with no vertex inside it, is not seen.
bool QuadWithinRing(const std::array<Point2, 4>& quad, const std::vector<Point2>& ring);
// Angle in degrees, [0, 180], between the heading of `from` and the direction from it to `to`
// (0 when the points coincide): NAVSIM's and nuPlan's ahead / behind tests.
double BearingDeg(const Pose2& from, const Point2& to);
// Corners of a box centered at X_W_center, order FL, RL, RR, FR.
std::array<Point2, 4> BoxCorners(const Pose2& X_W_center, double half_length_m,
                                 double half_width_m);
// Corners of the ego's box for its rear-axle pose, order FL, RL, RR, FR.
std::array<Point2, 4> EgoCorners(const Pose2& X_W_rear_axle, const VehicleParams& vehicle);

}  // namespace wrft::scoring
