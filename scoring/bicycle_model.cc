// Bicycle propagation: lagged commands, Euler integration with the old speed and steering.
#include "scoring/bicycle_model.h"

#include <algorithm>
#include <cmath>

#include "core/pose2.h"

namespace wrft::scoring {

SimState PropagateBicycle(const SimState& s, const BicycleCommand& cmd, double dt_s,
                          const VehicleParams& vehicle) {
  const double accel =
      s.ax_mps2 + (dt_s / (dt_s + vehicle.accel_time_constant_s)) * (cmd.accel_mps2 - s.ax_mps2);
  const double steering_rate =
      (dt_s / (dt_s + vehicle.steering_time_constant_s)) * cmd.steering_rate_radps;

  SimState n = s;
  const double v = s.vx_mps;
  n.x_m = s.x_m + v * std::cos(s.heading_rad) * dt_s;
  n.y_m = s.y_m + v * std::sin(s.heading_rad) * dt_s;
  n.heading_rad =
      WrapAngle(s.heading_rad + v * std::tan(s.steering_angle_rad) / vehicle.wheel_base_m * dt_s);
  n.vx_mps = v + accel * dt_s;
  n.vy_mps = 0.0;
  n.steering_angle_rad =
      std::clamp(s.steering_angle_rad + steering_rate * dt_s, -vehicle.max_steering_angle_rad,
                 vehicle.max_steering_angle_rad);
  n.steering_rate_radps = steering_rate;
  n.yaw_rate_radps = n.vx_mps * std::tan(n.steering_angle_rad) / vehicle.wheel_base_m;
  n.yaw_accel_radps2 = (n.yaw_rate_radps - s.yaw_rate_radps) / dt_s;
  n.ax_mps2 = accel;
  n.ay_mps2 = 0.0;
  return n;
}

}  // namespace wrft::scoring
