// A progress term for the RFT reward (not the paper's; docs/worldrft.md, "Progress"): NAVSIM's
// ego progress (EP) among one group's samples, so that a sample which brakes without need scores
// below one which keeps going. The collision reward alone prefers the slowest sample of any group
// in which one collides and is indifferent everywhere else.
#pragma once

namespace wrft::train {

// samples_xy: G x T x 2 floats and mean_xy: T x 2, rear-axle positions in the ego frame at
// planning time (m; the plan starts at the origin). rewards: G x T, the collision (and off-road)
// rewards, updated in place.
//
// A sample's progress is the arc length of its last point projected onto the mean plan's path
// (origin, then its points; extended straight past its end so a sample that outruns it keeps
// counting). A sample failed if any of its rewards is negative. EP_g = progress_g / the best
// progress of the samples that did not fail; 1 for all of them when that best is under
// threshold_m (NAVSIM's 5 m: no progress to compare); 0 for a failed sample (NAVSIM masks the
// progress of a plan that fails NC or DAC). Adds weight * EP_g to each sample's last point, which
// the reverse cumulative advantage credits to all its points.
void AddProgressRewards(const float* samples_xy, const float* mean_xy, int G, int T, double weight,
                        float* rewards, double threshold_m = 5.0);

}  // namespace wrft::train
