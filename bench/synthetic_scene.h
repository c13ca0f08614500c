// Seeded synthetic scoring scenes for benchmarks: a chain of straight road segments of 5 lanes
// each (lanes = 5 x segments) and agents driving on them around the ego.
#pragma once

#include <vector>

#include "core/trajectory.h"
#include "scoring/scene.h"

namespace wrft::bench {

scoring::ScoringScene SyntheticScene(int num_lanes, int num_agents, unsigned seed);
// Plausible plans: 8 poses at 0.5 s, speeds 0..15 m/s, lateral drift up to 3 m.
std::vector<Trajectory> SyntheticPlans(int count, unsigned seed);

}  // namespace wrft::bench
