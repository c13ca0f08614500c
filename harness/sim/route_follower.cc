// Centerline following by arc length.
#include "harness/sim/route_follower.h"

#include <algorithm>

#include "scoring/centerline.h"
#include "scoring/map_index.h"

namespace wrft::harness {

RouteFollower::RouteFollower(const World& world, double speed_mps) : speed_mps_(speed_mps) {
  const scoring::MapIndex index = scoring::BuildMapIndex(world.map(), world.route());
  const Pose2 start = world.Snapshot().ego.X_W_rear_axle;
  path_ =
      scoring::FindCenterline(world.map(), world.route(), start, index, scoring::VehicleParams())
          .path;
  s_m_ = path_.Project({start.x, start.y});
}

void RouteFollower::Advance(World& world, double dt_s) {
  s_m_ = std::min(s_m_ + speed_mps_ * dt_s, std::max(0.0, path_.LengthM() - 5.0));
  world.ApplyEgo(path_.PoseAt(s_m_), speed_mps_);
}

}  // namespace wrft::harness
