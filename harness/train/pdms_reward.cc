#include "harness/train/pdms_reward.h"

#include "harness/eval/tracker_inverse.h"
#include "harness/train/collision_reward.h"

namespace wrft::train {

std::vector<double> SamplePdms(const float* samples_xy, int G, int T, double interval_s,
                               const scoring::ScoringScene& scene,
                               const scoring::ProposalScore& reference,
                               const scoring::ScorerConfig& config, int shape_iterations) {
  scoring::ScorerConfig pdms_only = config;
  pdms_only.epdms = false;  // the reward is v1.1's PDMS; EPDMS's columns would cost time
  const scoring::PdmScorer scorer(scene, pdms_only);
  std::vector<Trajectory> plans;
  plans.reserve(G);
  harness::TrackerInverseOptions shape;
  shape.iterations = shape_iterations;
  for (int g = 0; g < G; ++g) {
    const Trajectory plan =
        SampleAsPlan(samples_xy + static_cast<size_t>(g) * T * 2, T, interval_s);
    plans.push_back(  // shape_iterations 0: the sample as it is
        harness::InvertTracker(scene.ego, plan, config.vehicle, config.lqr, shape).plan_ego);
  }
  std::vector<double> out;
  out.reserve(G);
  for (const scoring::ProposalScore& s : scorer.ScorePlans(reference, plans))
    out.push_back(s.valid ? s.pdms : 0.0);
  return out;
}

void AddPdmsRewards(const std::vector<double>& pdms, int T, double weight, float* rewards) {
  for (size_t g = 0; g < pdms.size(); ++g)
    rewards[g * T + T - 1] += static_cast<float>(weight * pdms[g]);
}

}  // namespace wrft::train
