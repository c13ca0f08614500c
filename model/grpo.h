// The GRPO math of WorldRFT's reinforcement fine-tuning as plain functions on tensors
// (docs/worldrft.md, "Reinforcement fine-tuning"). Shapes: G samples of a group, T points,
// 2 coordinates (x, y) per point.
#pragma once

#include <torch/torch.h>

namespace wrft::model {

// Diagonal Gaussian log density of x under N(mu, exp(log_std)^2), summed over the last dim.
// [..., 2] -> [...].
torch::Tensor GaussianLogProb(const torch::Tensor& x, const torch::Tensor& mu,
                              const torch::Tensor& log_std);
// Log density of x under the marginal, point by point, of a plan drawn as mu + z * direction +
// eps with one z ~ N(0, scale_std^2) per plan and eps ~ N(0, exp(log_std)^2) per coordinate:
// each point is N(mu, diag(exp(log_std)^2) + scale_std^2 direction direction^T), a diagonal plus
// rank-one covariance (the matrix determinant lemma and Sherman-Morrison, no inverse formed).
// scale_std 0 gives GaussianLogProb. [..., 2] -> [...].
torch::Tensor ScaledPlanLogProb(const torch::Tensor& x, const torch::Tensor& mu,
                                const torch::Tensor& log_std, const torch::Tensor& direction,
                                double scale_std);
// The same distribution's marginal along each point's direction: the log density of
// u = (x - mu) . d / |d| under N(0, d^T diag(exp(log_std)^2) d / |d|^2 + scale_std^2 |d|^2), how far
// along the plan (how fast) a point lies, whatever its offset across. A point whose direction is
// 0 (a plan that stands) gives a constant. [..., 2] -> [...].
torch::Tensor AlongPlanLogProb(const torch::Tensor& x, const torch::Tensor& mu,
                               const torch::Tensor& log_std, const torch::Tensor& direction,
                               double scale_std);
// Entropy of that Gaussian, summed over the last dim. [..., 2] -> [...].
torch::Tensor GaussianEntropy(const torch::Tensor& log_std);
// Per point: (r - mean over the group) / max(std over the group (population std), std_floor); 0
// where the std is 0. [G, T] -> [G, T]. std_floor > 0 keeps a small reward difference small: without
// it any spread, however slight, is scaled to unit advantages (docs/worldrft.md, "Progress").
torch::Tensor GroupRelativeRewards(const torch::Tensor& rewards, double std_floor = 0.0);
// Advantage of point j = sum of relative rewards of points j .. T-1. [G, T] -> [G, T].
torch::Tensor ReverseCumulativeAdvantage(const torch::Tensor& relative);
// min(ratio * adv, clip(ratio, 1 - eps, 1 + eps) * adv), elementwise.
torch::Tensor ClippedObjective(const torch::Tensor& ratio, const torch::Tensor& advantage,
                               double eps);
// 0.5 (log det Sigma + (mu_ref - mu)^T Sigma^-1 (mu_ref - mu) + 2 log 2 pi) per point, the NLL of
// the reference mean under the current Gaussian. [..., 2] -> [...].
torch::Tensor GaussianKlToReference(const torch::Tensor& mu_ref, const torch::Tensor& mu,
                                    const torch::Tensor& log_std);
// Mean squared L2 distance between current and reference means. [..., 2] -> scalar.
torch::Tensor ReferenceL2(const torch::Tensor& mu, const torch::Tensor& mu_ref);
// Mean over points of the squared offset of mu from mu_ref across the reference plan: the
// component of mu - mu_ref along the unit normal of the reference's tangent at each point
// (PlanSpeedDirection's), m^2. A point whose reference stands (no tangent) counts 0. Holds the
// path while leaving the speed free. [..., T, 2] -> [].
torch::Tensor AcrossPlanL2(const torch::Tensor& mu, const torch::Tensor& mu_ref);

// How far the mean plan's points lie behind its start (not the paper's; `wrft rft
// --behind-start-penalty`): the mean over points of max(0, -x)^2, m^2, x ahead in the ego frame.
// 0 for a plan that never backs up; its gradient moves a point behind the start forwards only.
torch::Tensor BehindStartL2(const torch::Tensor& mu);

// The step from each point to the next, the first from the ego's origin: a plan seen as the
// displacements it is drawn with one at a time. [..., T, 2] -> [..., T, 2]; PointsFromSteps
// (a cumulative sum) undoes it. The map has unit Jacobian, so densities, ratios and KLs of a
// plan are the same whether taken over its points or its steps.
torch::Tensor StepsFromPoints(const torch::Tensor& points);
torch::Tensor PointsFromSteps(const torch::Tensor& steps);

struct GrpoCoefficients {
  double clip_eps = 0.2;
  double kl = 0.1;
  double reference = 0.12;
  double entropy = 0.1;
  double std_floor = 0.0;  // GroupRelativeRewards' (0: the paper's normalisation)
};

struct GrpoTerms {
  torch::Tensor loss;       // -J + kl * KL + reference * L2 - entropy * H
  torch::Tensor objective;  // J, mean clipped objective
  torch::Tensor kl, reference, entropy;
  // Share of points whose ratio lies outside [1 - clip_eps, 1 + clip_eps] (detached, for logs).
  torch::Tensor clip_fraction;
};

// The direction a plan's points move when it is driven along the same path at 1 + z times the
// speed, to first order in z: point j moves by z * s_j * t_j, s_j its arc length from the ego's
// origin along the plan, t_j the unit tangent there (from its neighbours; the last point's from
// the one before). A plan that stands (no length) gives 0. [..., T, 2] -> [..., T, 2].
//
// standing_chord_m > 0 (not the paper's; `wrft rft --standing-forward`): where the chord between a
// point's neighbours is shorter than that, its tangent leans towards straight ahead (the ego
// frame's +x), wholly so at a chord of 0: the tangent of chord + (standing_chord_m - |chord|) x
// (1, 0). A standing plan's points scatter by centimetres, so their chords point anywhere, and
// the along-plan ratios (PlanScaleSpread) would move a waiting plan's points along those random
// directions, sideways and backwards, towards whichever sample kept clear. Chords at least that
// long keep their own tangent exactly; a backward chord longer than half of it still points
// backwards (at exactly half, straight back, the direction is 0).
torch::Tensor PlanSpeedDirection(const torch::Tensor& points, double standing_chord_m = 0.0);

// The direction a plan's points move when it is shifted w metres to its left, reaching the full
// shift over the first half of its points (2 s of an 8-point, 4 s plan) and keeping it: per point
// min(1, (j + 1) / (T / 2)) times the unit normal (left of the tangent PlanSpeedDirection takes),
// 0 where the plan stands. [..., T, 2] -> [..., T, 2] (unit-free: multiply by w in m).
torch::Tensor PlanLateralDirection(const torch::Tensor& points, double standing_chord_m = 0.0);

// A sampling distribution wider than the Gaussian head along one direction per point: the
// samples were drawn as mu + z * direction + eps (ScaledPlanLogProb). direction [G, T, 2], fixed
// (detached) while the policy moves; std 0: the head's own Gaussian.
struct PlanScaleSpread {
  torch::Tensor direction;
  double std = 0.0;
  // The ratios from each point's marginal along its direction (AlongPlanLogProb): the clipped
  // objective then moves the mean plan only along itself (its speed); the KL, the reference term
  // and the entropy stay the whole distribution's and hold it across.
  bool along_plan_ratio = false;
  // Exploration across the plan too (with along_plan_ratio only): samples also shifted by
  // w * lateral_direction, w ~ N(0, lateral_std^2) per sample (PlanLateralDirection). The ratios
  // then add each point's marginal across the plan (AlongPlanLogProb along lateral_direction) to
  // the one along it: a pseudo-likelihood of the two 1-D marginals, exact where the plan is
  // straight. The KL and the entropy stay those of the speed spread alone.
  torch::Tensor lateral_direction{};  // undefined unless lateral_std > 0
  double lateral_std = 0.0;
  // Where the across marginal is centred, as an offset from mu [G, T, 2] (detached): each sample's
  // re-timed point minus the sampling mean plan's, for samples re-timed along a bending plan
  // (wrft rft --exact-retime), whose points lie metres across the mean point's normal before any
  // lateral shift. Undefined: mu itself (exact for the first-order speed spread, which moves
  // each point along its tangent).
  torch::Tensor lateral_centre_offset{};
};

// The log density GRPO's ratios take of x under the sampling distribution `spread` describes
// around mu: the head's Gaussian (std 0), widened along the plan (ScaledPlanLogProb), or with
// along_plan_ratio the marginal along the plan plus, with a lateral spread, the one across it
// (AlongPlanLogProb). The samples' old log-probabilities and every epoch's ratios both use it.
// [..., 2] -> [...].
torch::Tensor SampleLogProb(const torch::Tensor& x, const torch::Tensor& mu,
                            const torch::Tensor& log_std, const PlanScaleSpread& spread);

// samples, mu, mu_ref [G, T, 2]; log_std [G, T, 2]; old_log_prob [G, T] (detached, of the
// sampling policy); rewards [G, T] (e.g. -1 per point in collision). Where `spread` has a std,
// the ratios, the KL and the entropy are those of the sampling distribution it widens: along the
// plan the KL then holds the mean to the reference as loosely as the samples spread, across it
// as tightly as the head's std.
GrpoTerms GrpoLoss(const torch::Tensor& samples, const torch::Tensor& mu,
                   const torch::Tensor& log_std, const torch::Tensor& mu_ref,
                   const torch::Tensor& old_log_prob, const torch::Tensor& rewards,
                   const GrpoCoefficients& c, const PlanScaleSpread& spread = {});

}  // namespace wrft::model
