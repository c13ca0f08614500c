// The ego vehicle's dynamic state: pose of the rear axle in world, velocity and acceleration in the
// body frame (x forward, y left), as NAVSIM's ego status carries it.
#pragma once

#include "core/pose2.h"

namespace wrft {

struct EgoState {
  double time_s = 0.0;
  Pose2 X_W_rear_axle;            // rear-axle pose in world
  Point2 velocity_body_mps;       // (vx, vy) body frame
  Point2 acceleration_body_mps2;  // (ax, ay) body frame
  double yaw_rate_radps = 0.0;
  double steering_angle_rad = 0.0;  // front wheel angle, kinematic bicycle
};

}  // namespace wrft
