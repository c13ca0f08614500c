// Drives the ego along its route's centerline at a set speed: the scripted ego used by `wrft
// render`, the tests, and (later) the sumo-expert warm start. Not a policy.
#pragma once

#include "harness/sim/world.h"
#include "scoring/path.h"

namespace wrft::harness {

class RouteFollower {
 public:
  RouteFollower(const World& world, double speed_mps);
  // Moves the ego dt_s further along the centerline (World::ApplyEgo); stops 5 m before its end.
  void Advance(World& world, double dt_s);
  const scoring::Path& path() const { return path_; }

 private:
  scoring::Path path_;
  double s_m_ = 0.0;
  double speed_mps_ = 0.0;
};

}  // namespace wrft::harness
