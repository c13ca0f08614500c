// Kinematic bicycle model with first-order actuator lags, as NAVSIM simulates proposals.
#pragma once

#include "scoring/sim_state.h"
#include "scoring/vehicle_params.h"

namespace wrft::scoring {

struct BicycleCommand {
  double accel_mps2 = 0.0;
  double steering_rate_radps = 0.0;
};

// One step of dt_s from `state` under `command` (see docs/scoring.md, "Bicycle propagation").
SimState PropagateBicycle(const SimState& state, const BicycleCommand& command, double dt_s,
                          const VehicleParams& vehicle);

}  // namespace wrft::scoring
