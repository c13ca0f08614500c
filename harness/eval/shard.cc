#include "harness/eval/shard.h"

#include <algorithm>
#include <stdexcept>
#include <thread>

namespace wrft::harness {

std::pair<int, int> ParseShard(const std::string& shard, const std::string& flag) {
  if (shard.empty()) return {0, 1};
  const size_t slash = shard.find('/');
  int i = -1, n = 0;
  try {
    i = std::stoi(shard.substr(0, slash));
    n = std::stoi(shard.substr(slash + 1));
  } catch (...) {
  }
  if (slash == std::string::npos || n < 1 || i < 0 || i >= n) {
    throw std::invalid_argument(flag + " '" + shard + "': expected i/n with 0 <= i < n");
  }
  return {i, n};
}

int ThreadsPerWorker(int jobs) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  return std::max(1, cores / std::max(1, jobs));
}

}  // namespace wrft::harness
