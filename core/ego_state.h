// The ego vehicle's dynamic state as NAVSIM's tracker starts from it: pose of the rear axle in
// world, velocity and acceleration of the rear axle in the body frame (x forward, y left), yaw
// rate and yaw acceleration (NAVSIM's angular velocity and acceleration) and the tire steering
// angle. A scene file may leave the last three out (0); in closed loop the executed state fills
// them.
#pragma once

#include "core/pose2.h"

namespace wrft {

struct EgoState {
  double time_s = 0.0;
  Pose2 X_W_rear_axle;            // rear-axle pose in world
  Point2 velocity_body_mps;       // (vx, vy) body frame
  Point2 acceleration_body_mps2;  // (ax, ay) body frame
  double yaw_rate_radps = 0.0;
  double yaw_accel_radps2 = 0.0;
  double steering_angle_rad = 0.0;  // tire (front wheel) angle, kinematic bicycle
};

}  // namespace wrft
