// `wrft merge`: shard runs into one run.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace wrft::harness {

int MergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                 std::ostream& out);

}  // namespace wrft::harness
