// A plan's validity and PDMS sub-scores under NAVSIM's column names, the one place that spells
// them for `wrft score --json` and the run's episode files.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

#include "scoring/pdm_scorer.h"

namespace wrft::harness {

// NAVSIM v2.2's columns beside them: those whose meaning changed carry a "v2_" prefix, the new
// ones their NAVSIM names; "two_frame_extended_comfort" is null when the window has no previous
// plan. docs/scoring.md, "EPDMS".
inline nlohmann::json SubScoresJson(const scoring::ProposalScore& s) {
  nlohmann::json j = {{"valid", s.valid},
                      {"no_at_fault_collisions", s.nc},
                      {"drivable_area_compliance", s.dac},
                      {"driving_direction_compliance", s.ddc},
                      {"time_to_collision_within_bound", s.ttc},
                      {"comfort", s.comfort},
                      {"ego_progress", s.ep},
                      {"score", s.pdms}};
  if (s.v2.computed || !s.valid) {
    j["v2_no_at_fault_collisions"] = s.v2.nc;
    j["v2_drivable_area_compliance"] = s.v2.dac;
    j["v2_driving_direction_compliance"] = s.v2.ddc;
    j["traffic_light_compliance"] = s.v2.tlc;
    j["v2_ego_progress"] = s.v2.ep;
    j["v2_time_to_collision_within_bound"] = s.v2.ttc;
    j["lane_keeping"] = s.v2.lk;
    j["history_comfort"] = s.v2.hc;
    j["two_frame_extended_comfort"] =
        std::isnan(s.v2.ec) ? nlohmann::json(nullptr) : nlohmann::json(s.v2.ec);
    j["epdms"] = s.v2.epdms;
  }
  return j;
}

// The v2.2 window columns in scores.csv order (after NAVSIM v1.1's).
inline constexpr const char* kEpdmsColumns[] = {
    "v2_no_at_fault_collisions", "v2_drivable_area_compliance", "v2_driving_direction_compliance",
    "traffic_light_compliance",  "v2_ego_progress",             "v2_time_to_collision_within_bound",
    "lane_keeping",              "history_comfort",             "two_frame_extended_comfort",
    "epdms"};

}  // namespace wrft::harness
