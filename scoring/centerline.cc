// Start-lane choice and Dijkstra over on-route lanes.
#include "scoring/centerline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "scoring/geometry2.h"

namespace wrft::scoring {

namespace {

// The heading at point i of a lane's centerline: towards the next point at least 1 um away, or
// from the one before for the last (0 for a lane of one point).
double LaneHeadingAt(const std::vector<Point2>& c, size_t i) {
  auto far = [](const Point2& a, const Point2& b) {
    return std::hypot(b.x - a.x, b.y - a.y) >= 1e-6;
  };
  for (size_t j = i + 1; j < c.size(); ++j) {
    if (far(c[i], c[j])) return std::atan2(c[j].y - c[i].y, c[j].x - c[i].x);
  }
  for (size_t j = i; j-- > 0;) {
    if (far(c[j], c[i])) return std::atan2(c[i].y - c[j].y, c[i].x - c[j].x);
  }
  return 0.0;
}

// NAVSIM's heading error of a starting-lane candidate: at the lane's point nearest the rear axle.
double HeadingError(const Lane& lane, const Pose2& pose) {
  const std::vector<Point2>& c = lane.centerline;
  size_t nearest = 0;
  double nearest_m = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < c.size(); ++i) {
    const double d = std::hypot(c[i].x - pose.x, c[i].y - pose.y);
    if (d < nearest_m) nearest_m = d, nearest = i;
  }
  return std::abs(WrapAngle(LaneHeadingAt(c, nearest) - pose.yaw_rad));
}

}  // namespace

Centerline FindCenterline(const Map& map, const Route& route, const Pose2& X_W_rear_axle,
                          const MapIndex& index, const VehicleParams& vehicle, int search_depth) {
  // On-route lanes and the order of their road segments along the route.
  std::unordered_map<std::string, int> segment_order;
  std::unordered_map<int, int> lane_segment;  // lane index -> segment order
  for (const std::string& id : route.lane_ids) {
    const Lane* lane = map.FindLane(id);
    if (!lane) continue;
    const std::string seg = lane->road_segment_id.empty() ? lane->id : lane->road_segment_id;
    auto it = segment_order.find(seg);
    if (it == segment_order.end()) {
      it = segment_order.emplace(seg, static_cast<int>(segment_order.size())).first;
    }
    lane_segment[static_cast<int>(lane - map.lanes.data())] = it->second;
  }
  if (lane_segment.empty()) throw std::invalid_argument("centerline: the route has no map lanes");

  // Start (NAVSIM's _get_starting_lane): the on-route lane under the rear axle with the smallest
  // heading error; else the first on-route lane, in route order, holding the box centre; else the
  // one whose polygon is nearest the ego's box.
  const Pose2& X = X_W_rear_axle;
  int start = -1;
  std::vector<int> under;
  index.route_lanes.Containing({X.x, X.y}, &under);
  double best = std::numeric_limits<double>::infinity();
  for (int lane : under) {
    const double err = HeadingError(map.lanes[lane], X);
    if (err < best) best = err, start = lane;
  }
  if (start < 0) {
    const Point2 center = X * Point2{vehicle.RearAxleToCenterM(), 0.0};
    const std::array<Point2, 4> ego_box = EgoCorners(X, vehicle);
    double closest = std::numeric_limits<double>::infinity();
    for (const std::string& id : route.lane_ids) {
      const Lane* lane = map.FindLane(id);
      if (!lane || lane->polygon.ring.size() < 3) continue;
      const int index_of = static_cast<int>(lane - map.lanes.data());
      if (PointStrictlyInside(lane->polygon.ring, center)) {
        start = index_of;
        break;
      }
      const double d = QuadRingDistance(ego_box, lane->polygon.ring);
      if (d < closest) closest = d, start = index_of;
    }
  }
  if (start < 0) throw std::invalid_argument("centerline: no on-route lane has a polygon");

  // Dijkstra by lane length over on-route successors, up to search_depth segments ahead.
  const int start_order = lane_segment.at(start);
  const int target_order =
      std::min(start_order + search_depth - 1, static_cast<int>(segment_order.size()) - 1);
  std::unordered_map<int, double> cost;
  std::unordered_map<int, int> parent;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  cost[start] = 1.0;
  open.push({1.0, start});
  int goal = -1, deepest = start;
  while (!open.empty()) {
    const auto [c, lane] = open.top();
    open.pop();
    if (c > cost[lane]) continue;
    const int order = lane_segment.at(lane);
    if (order == target_order) {
      goal = lane;
      break;
    }
    const int deepest_order = lane_segment.at(deepest);
    if (order > deepest_order || (order == deepest_order && c < cost[deepest])) deepest = lane;
    for (const std::string& succ_id : map.lanes[lane].successor_ids) {
      const Lane* succ = map.FindLane(succ_id);
      if (!succ) continue;
      const int s = static_cast<int>(succ - map.lanes.data());
      auto seg = lane_segment.find(s);
      if (seg == lane_segment.end() || seg->second < order) continue;
      const double nc = c + PolylineLength(succ->centerline);
      auto it = cost.find(s);
      if (it == cost.end() || nc < it->second) {
        cost[s] = nc;
        parent[s] = lane;
        open.push({nc, s});
      }
    }
  }
  if (goal < 0) goal = deepest;

  std::vector<int> chain{goal};
  while (chain.back() != start) chain.push_back(parent.at(chain.back()));
  std::reverse(chain.begin(), chain.end());

  Centerline out;
  // Each lane's points with their own headings, as NAVSIM joins its lanes' discrete paths: a
  // point's heading is towards the lane's next distinct point (the last one's, from the one
  // before), so the step from one lane's end to the next lane's start never sets a heading.
  std::vector<Point2> points;
  std::vector<double> headings;
  for (int lane : chain) {
    out.lane_ids.push_back(map.lanes[lane].id);
    const std::vector<Point2>& c = map.lanes[lane].centerline;
    for (size_t i = 0; i < c.size(); ++i) {
      points.push_back(c[i]);
      headings.push_back(LaneHeadingAt(c, i));
    }
  }
  out.path = Path(points, headings);
  out.speed_limit_mps = map.lanes[start].speed_limit_mps;
  return out;
}

}  // namespace wrft::scoring
