// `wrft compare`: runs side by side (overall, per family, per tag: PDMS and every sub-score;
// episode figures), the differences against the first run, a per-family bar chart, and the
// scenarios whose PDMS changed most between the first two runs with both BEV pictures. This is
// how a user reads "did my change help".
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace wrft::harness {

struct CompareOptions {
  std::vector<std::string> run_dirs;  // wrft run folders; the first is the reference
  std::string out_dir;
  int top_changed = 10;  // scenarios listed with both BEVs
};

struct CompareResult {
  std::vector<std::string> changed_scenarios;  // |PDMS difference| > 1e-9, largest first
};

// Writes out_dir/compare.md, compare.json, per_family.png and changed/<scenario>_<run>.png;
// changed/ is emptied first (it holds this comparison's pictures only), nothing else in out_dir is.
CompareResult CompareRuns(const CompareOptions& options, std::ostream& out);

}  // namespace wrft::harness
