// `wrft merge`: join shard runs (each a `wrft run --shard i/n` folder) into one run.
#include "harness/cli/merge_command.h"

#include <ostream>
#include <stdexcept>

#include "harness/eval/results.h"

namespace wrft::harness {

int MergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                 std::ostream& out) {
  if (shard_dirs.empty() || out_dir.empty())
    throw std::invalid_argument("wrft merge: give run folders and --out");
  const RunTotals totals = MergeRuns(shard_dirs, out_dir);
  out << "merged " << shard_dirs.size() << " runs into " << out_dir << ": " << totals.Describe()
      << "\n";
  return 0;
}

}  // namespace wrft::harness
