// A plan's validity and PDMS sub-scores under NAVSIM's column names, the one place that spells
// them for `wrft score --json` and the run's episode files.
#pragma once

#include <nlohmann/json.hpp>

#include "scoring/pdm_scorer.h"

namespace wrft::harness {

inline nlohmann::json SubScoresJson(const scoring::ProposalScore& s) {
  return {{"valid", s.valid},
          {"no_at_fault_collisions", s.nc},
          {"drivable_area_compliance", s.dac},
          {"driving_direction_compliance", s.ddc},
          {"time_to_collision_within_bound", s.ttc},
          {"comfort", s.comfort},
          {"ego_progress", s.ep},
          {"score", s.pdms}};
}

}  // namespace wrft::harness
