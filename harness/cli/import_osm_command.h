// `wrft scenarios import-osm`: an OpenStreetMap extract -> a drivable SUMO network (netconvert with
// junction joining, ramp and traffic-light guessing) and a suite of scenarios on random routes
// through it, then `wrft scenarios check --run` on that suite (docs/scenarios.md).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

namespace wrft::harness {

struct ImportOsmOptions {
  std::string osm_path;
  std::string out_dir;
  int count = 10;         // scenarios (random routes) to write
  uint64_t seed = 1;      // route sampling
  double duration_s = 15.0;
  double check_run_s = 5.0;  // each scenario is opened in SUMO and stepped this long
};

// Returns the number of problems `scenarios check` found (0: the suite is ready); throws with the
// file and what failed for a missing OSM file, a failed netconvert or a network without routes.
int RunImportOsm(const ImportOsmOptions& options, std::ostream& out);

}  // namespace wrft::harness
