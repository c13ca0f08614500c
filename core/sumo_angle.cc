// SUMO heading conversion: yaw = pi/2 - angle, in the two units.
#include "core/sumo_angle.h"

#include <cmath>

#include "core/pose2.h"

namespace wrft {

double SumoAngleDegToYawRad(double sumo_angle_deg) {
  return WrapAngle(kPi / 2.0 - sumo_angle_deg * kPi / 180.0);
}

double YawRadToSumoAngleDeg(double yaw_rad) {
  double deg = std::fmod(90.0 - yaw_rad * 180.0 / kPi, 360.0);
  if (deg < 0.0) deg += 360.0;
  return deg >= 360.0 ? deg - 360.0 : deg;
}

}  // namespace wrft
