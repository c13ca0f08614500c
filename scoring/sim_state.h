// One state of the simulated ego, NAVSIM's 11 fields: rear-axle pose in world, velocity and
// acceleration in the body frame, steering and yaw rates.
#pragma once

#include <array>

namespace wrft::scoring {

struct SimState {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double ax_mps2 = 0.0;
  double ay_mps2 = 0.0;
  double steering_angle_rad = 0.0;
  double steering_rate_radps = 0.0;
  double yaw_rate_radps = 0.0;
  double yaw_accel_radps2 = 0.0;
};

// Field names in the order of NAVSIM's StateIndex, for JSON and CSV output.
inline constexpr std::array<const char*, 11> kSimStateFieldNames = {"x",
                                                                    "y",
                                                                    "heading",
                                                                    "velocity_x",
                                                                    "velocity_y",
                                                                    "acceleration_x",
                                                                    "acceleration_y",
                                                                    "steering_angle",
                                                                    "steering_rate",
                                                                    "angular_velocity",
                                                                    "angular_acceleration"};

inline std::array<double, 11> SimStateFields(const SimState& s) {
  return {s.x_m,
          s.y_m,
          s.heading_rad,
          s.vx_mps,
          s.vy_mps,
          s.ax_mps2,
          s.ay_mps2,
          s.steering_angle_rad,
          s.steering_rate_radps,
          s.yaw_rate_radps,
          s.yaw_accel_radps2};
}

}  // namespace wrft::scoring
