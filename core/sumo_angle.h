// The one place where SUMO's heading convention (degrees, clockwise from north) meets wrft's
// (radians, counter-clockwise from +x east). Convert at the SUMO boundary and nowhere else.
#pragma once

namespace wrft {

// SUMO angle in degrees clockwise from north -> yaw in [-pi, pi) counter-clockwise from +x.
double SumoAngleDegToYawRad(double sumo_angle_deg);
// Yaw in radians counter-clockwise from +x -> SUMO angle in [0, 360) degrees clockwise from north.
double YawRadToSumoAngleDeg(double yaw_rad);

}  // namespace wrft
