#include "harness/train/state_pick.h"

#include <algorithm>
#include <cstdint>

namespace wrft::train {

int SlotWindow(int j, int per_episode, int windows) {
  return static_cast<int>(static_cast<int64_t>(j) * windows / per_episode);
}

bool RewardsDiffer(const float* r, int G, int T) {
  for (int j = 0; j < T; ++j) {
    for (int g = 1; g < G; ++g) {
      if (r[g * T + j] != r[j]) return true;
    }
  }
  return false;
}

std::vector<size_t> PickInformativeStates(const std::vector<bool>& informative, size_t keep) {
  std::vector<size_t> yes, no, picked;
  for (size_t i = 0; i < informative.size(); ++i) (informative[i] ? yes : no).push_back(i);
  if (informative.empty()) return picked;
  auto take = [&picked](const std::vector<size_t>& from, size_t n) {
    for (size_t j = 0; j < n; ++j) {
      picked.push_back(from[SlotWindow(static_cast<int>(j), static_cast<int>(n),
                                       static_cast<int>(from.size()))]);
    }
  };
  const size_t from_yes = no.empty() ? keep : std::min(keep, yes.size());
  if (from_yes > 0) take(yes, from_yes);
  if (keep > from_yes) take(no, keep - from_yes);
  std::sort(picked.begin(), picked.end());
  return picked;
}

}  // namespace wrft::train
