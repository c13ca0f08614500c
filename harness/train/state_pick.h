// Which closed-loop states an RFT iteration keeps (`wrft rft --informative-states`).
#pragma once

#include <cstddef>
#include <vector>

namespace wrft::train {

// The window of slot j of `per_episode` evenly spaced slots over `windows` windows (a window
// repeats when there are fewer windows than slots): j * windows / per_episode.
int SlotWindow(int j, int per_episode, int windows);

// Whether a group's rewards r [G, T] (row-major, sample by sample) give any advantage: some point
// where two samples score differently (the group-relative reward is 0 wherever a point's rewards
// are all equal, and so is every advantage that sums only such points).
bool RewardsDiffer(const float* r, int G, int T);

// `keep` of the candidates, as ascending indices: the informative ones first, evenly spaced among
// them, then the rest evenly spaced among the others. A list shorter than what it must give is
// repeated, as an episode's windows are when it has fewer than it keeps. No candidates: none.
std::vector<size_t> PickInformativeStates(const std::vector<bool>& informative, size_t keep);

}  // namespace wrft::train
