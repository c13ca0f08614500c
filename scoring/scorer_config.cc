// ScorerConfig checks.
#include "scoring/scorer_config.h"

#include <stdexcept>
#include <string>

namespace wrft::scoring {

void ScorerConfig::ValidateOrThrow() const {
  auto demand = [](bool ok, const char* field, const char* rule) {
    if (!ok) throw std::invalid_argument(std::string("ScorerConfig.") + field + " " + rule);
  };
  demand(num_states >= 3, "num_states", "must be >= 3");
  demand(dt_s > 0.0, "dt_s", "must be > 0");
  demand(weight_ep >= 0 && weight_ttc >= 0 && weight_comfort >= 0 && weight_ddc >= 0, "weight_*",
         "must be >= 0");
  demand(weight_ep + weight_ttc + weight_comfort + weight_ddc > 0.0, "weight_*",
         "must not all be 0");
  demand(vehicle.wheel_base_m > 0.0, "vehicle.wheel_base_m", "must be > 0");
  demand(progress_threshold_m >= 0.0, "progress_threshold_m", "must be >= 0");
  for (double l : ttc_lookaheads_s) demand(l >= 0.0, "ttc_lookaheads_s", "must be >= 0");
}

}  // namespace wrft::scoring
