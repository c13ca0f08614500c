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
};
int RegressCommand(const RegressOptions& options, std::ostream& out);

}  // namespace wrft::harness
