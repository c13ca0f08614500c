// Ego vehicle geometry and dynamics used by scoring and execution. Defaults are NAVSIM's ego (a
// Chrysler Pacifica, nuPlan's get_pacifica_parameters) and its kinematic bicycle model.
#pragma once

namespace wrft::scoring {

struct VehicleParams {
  double width_m = 2.297;
  double front_length_m = 4.049;  // rear axle to front bumper
  double rear_length_m = 1.127;   // rear axle to rear bumper
  double wheel_base_m = 3.089;
  double height_m = 1.777;
  double accel_time_constant_s = 0.2;      // first-order lag on the acceleration command
  double steering_time_constant_s = 0.05;  // first-order lag on the steering angle
  double max_steering_angle_rad = 1.0471975511965976;  // pi / 3

  double LengthM() const { return front_length_m + rear_length_m; }
  double HalfLengthM() const { return 0.5 * LengthM(); }
  double HalfWidthM() const { return 0.5 * width_m; }
  // Along the heading from the rear axle to the box center (1.461 m for the Pacifica).
  double RearAxleToCenterM() const { return front_length_m - HalfLengthM(); }
};

}  // namespace wrft::scoring
