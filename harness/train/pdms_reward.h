// The benchmark's own score as an RFT reward (not the paper's; docs/worldrft.md, "The PDMS
// reward"): each sample scored exactly as the closed loop scores a window's plan, NAVSIM v1.1's
// PDMS against the recorded scene (LQR tracking from NAVSIM's start state, at-fault collisions,
// drivable area on the tracked boxes, TTC, comfort, progress against PDM-Closed's reference). The
// per-point terms judge the raw sample points; this judges what NAVSIM scores, so a sample whose
// points stay on the road but whose tracked box leaves it is rewarded as the benchmark would.
#pragma once

#include <vector>

#include "scoring/pdm_scorer.h"
#include "scoring/scene.h"
#include "scoring/scorer_config.h"

namespace wrft::train {

// samples_xy: G x T x 2 floats, rear-axle positions in the ego frame at planning time (m), point
// j at (j + 1) x interval_s, headings as the collision reward takes them (PointHeadings); scene:
// the window's scoring scene (its agents the futures the window is scored against); reference:
// PDM-Closed's evaluated plan of that window, which the window's EP is normalised against (the
// episode's TickView::reference, or scoring::PlanPdmClosed(...).reference). Returns the G PDMS
// values in [0, 1] (0 for a sample the scorer finds invalid). shape_iterations > 0: each sample
// is scored as `tracked:N:` hands it to the tracker (harness/eval/tracker_inverse.h, from the
// scene's ego with config's vehicle and tracker), as --plan-shape executes it.
std::vector<double> SamplePdms(const float* samples_xy, int G, int T, double interval_s,
                               const scoring::ScoringScene& scene,
                               const scoring::ProposalScore& reference,
                               const scoring::ScorerConfig& config = {}, int shape_iterations = 0);

// Adds weight x PDMS_g to each sample's last point of rewards (G x T), which the reverse
// cumulative advantage credits to all of its points.
void AddPdmsRewards(const std::vector<double>& pdms, int T, double weight, float* rewards);

}  // namespace wrft::train
