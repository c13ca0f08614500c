// `wrft regress`: a run against a committed baseline.
#pragma once

#include <iosfwd>
#include <string>

namespace wrft::harness {

struct RegressOptions {
  std::string baseline;
  std::string run_dir;
  std::string write_baseline;  // write a baseline from run_dir to this path instead
  double mean_tolerance = 0.02;
  double scenario_tolerance = 0.05;
  std::string metric = "pdms";  // pdms (NAVSIM v1.1) | epdms (v2.2): the score compared
};
int RegressCommand(const RegressOptions& options, std::ostream& out);

}  // namespace wrft::harness
