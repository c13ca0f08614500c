#include "model/grpo.h"

#include <algorithm>
#include <cmath>

namespace wrft::model {

namespace {
constexpr double kLog2Pi = 1.8378770664093453;  // log(2 pi)

// Per point the unit normal left of the plan's tangent (PlanSpeedDirection's); 0 where it stands.
torch::Tensor UnitLeftNormal(const torch::Tensor& points, double standing_chord_m = 0.0) {
  const torch::Tensor direction = PlanSpeedDirection(points, standing_chord_m);
  const torch::Tensor tangent = direction / direction.norm(2, -1, true).clamp_min(1e-6);
  return torch::stack({-tangent.select(-1, 1), tangent.select(-1, 0)}, -1);
}
}

torch::Tensor GaussianLogProb(const torch::Tensor& x, const torch::Tensor& mu,
                              const torch::Tensor& log_std) {
  const torch::Tensor z = (x - mu) * torch::exp(-log_std);
  return (-0.5 * z * z - log_std - 0.5 * kLog2Pi).sum(-1);
}

namespace {
// c = 1 + a v^T D^-1 v of Sigma = D + a v v^T (a = scale_std^2, D = diag(exp(log_std)^2)):
// det Sigma = c det D (the matrix determinant lemma). [..., 2] -> [...].
torch::Tensor RankOneDeterminantFactor(const torch::Tensor& inv_var, const torch::Tensor& direction,
                                       double scale_std) {
  return 1.0 + scale_std * scale_std * (direction * direction * inv_var).sum(-1);
}
}  // namespace

torch::Tensor ScaledPlanLogProb(const torch::Tensor& x, const torch::Tensor& mu,
                                const torch::Tensor& log_std, const torch::Tensor& direction,
                                double scale_std) {
  if (scale_std <= 0.0) return GaussianLogProb(x, mu, log_std);
  const torch::Tensor inv_var = torch::exp(-2.0 * log_std);
  const torch::Tensor r = x - mu;
  const double a = scale_std * scale_std;
  // Sigma^-1 = D^-1 - a D^-1 v v^T D^-1 / c (Sherman-Morrison).
  const torch::Tensor c = RankOneDeterminantFactor(inv_var, direction, scale_std);
  const torch::Tensor r_v = (r * direction * inv_var).sum(-1);
  const torch::Tensor maha = (r * r * inv_var).sum(-1) - a * r_v * r_v / c;
  const double dims = static_cast<double>(x.size(-1));
  return -0.5 * (maha + 2.0 * log_std.sum(-1) + torch::log(c) + dims * kLog2Pi);
}

torch::Tensor AlongPlanLogProb(const torch::Tensor& x, const torch::Tensor& mu,
                               const torch::Tensor& log_std, const torch::Tensor& direction,
                               double scale_std) {
  const torch::Tensor length = direction.norm(2, -1, /*keepdim=*/true);
  const torch::Tensor unit = direction / length.clamp_min(1e-6);
  const torch::Tensor u = ((x - mu) * unit).sum(-1);
  const torch::Tensor var = ((unit * unit * torch::exp(2.0 * log_std)).sum(-1) +
                             scale_std * scale_std * length.squeeze(-1).pow(2))
                                .clamp_min(1e-12);
  return -0.5 * (u * u / var + torch::log(var) + kLog2Pi);
}

torch::Tensor GaussianEntropy(const torch::Tensor& log_std) {
  return (log_std + 0.5 * (1.0 + kLog2Pi)).sum(-1);
}

torch::Tensor GroupRelativeRewards(const torch::Tensor& rewards, double std_floor) {
  const torch::Tensor mean = rewards.mean(0, /*keepdim=*/true);
  const torch::Tensor std = (rewards - mean).pow(2).mean(0, true).sqrt();
  return torch::where(std > 0, (rewards - mean) / std.clamp_min(std::max(std_floor, 1e-12)),
                      torch::zeros_like(rewards));
}

torch::Tensor ReverseCumulativeAdvantage(const torch::Tensor& relative) {
  return relative.flip({1}).cumsum(1).flip({1});
}

torch::Tensor ClippedObjective(const torch::Tensor& ratio, const torch::Tensor& advantage,
                               double eps) {
  return torch::min(ratio * advantage, ratio.clamp(1.0 - eps, 1.0 + eps) * advantage);
}

torch::Tensor GaussianKlToReference(const torch::Tensor& mu_ref, const torch::Tensor& mu,
                                    const torch::Tensor& log_std) {
  const torch::Tensor log_det = 2.0 * log_std.sum(-1);
  const torch::Tensor maha = ((mu_ref - mu) * torch::exp(-log_std)).pow(2).sum(-1);
  return 0.5 * (log_det + maha + 2.0 * kLog2Pi);
}

torch::Tensor StepsFromPoints(const torch::Tensor& points) {
  const int64_t T = points.size(-2);
  if (T < 2) return points;
  return torch::cat(
      {points.narrow(-2, 0, 1), points.narrow(-2, 1, T - 1) - points.narrow(-2, 0, T - 1)}, -2);
}

torch::Tensor PlanSpeedDirection(const torch::Tensor& points, double standing_chord_m) {
  const int64_t T = points.size(-2);
  const torch::Tensor steps = StepsFromPoints(points);  // from the origin, then point to point
  const torch::Tensor arc = steps.norm(2, -1, /*keepdim=*/true).cumsum(-2);
  // Tangent at point j from point j - 1 (the origin for j = 0) to point j + 1 (itself at the end).
  const torch::Tensor origin = torch::zeros_like(points.narrow(-2, 0, 1));
  const torch::Tensor before = torch::cat({origin, points.narrow(-2, 0, T - 1)}, -2);
  const torch::Tensor after = torch::cat({points.narrow(-2, 1, T - 1), points.narrow(-2, T - 1, 1)}, -2);
  torch::Tensor chord = after - before;
  if (standing_chord_m > 0.0) {
    const torch::Tensor lean = (standing_chord_m - chord.norm(2, -1, true)).clamp_min(0.0);
    chord = chord + torch::cat({lean, torch::zeros_like(lean)}, -1);
  }
  const torch::Tensor tangent = chord / chord.norm(2, -1, true).clamp_min(1e-6);
  return arc * tangent;
}

torch::Tensor PlanLateralDirection(const torch::Tensor& points, double standing_chord_m) {
  const int64_t T = points.size(-2);
  const torch::Tensor normal = UnitLeftNormal(points, standing_chord_m);
  const double half = std::max<int64_t>(1, T / 2);
  const torch::Tensor ramp =
      (torch::arange(1, T + 1, points.options()) / half).clamp_max(1.0).unsqueeze(-1);  // [T, 1]
  return normal * ramp;
}

torch::Tensor PointsFromSteps(const torch::Tensor& steps) { return steps.cumsum(-2); }

torch::Tensor AcrossPlanL2(const torch::Tensor& mu, const torch::Tensor& mu_ref) {
  const torch::Tensor normal = UnitLeftNormal(mu_ref.detach());
  return ((mu - mu_ref.detach()) * normal).sum(-1).pow(2).mean();
}

torch::Tensor BehindStartL2(const torch::Tensor& mu) {
  return (-mu.select(-1, 0)).clamp_min(0.0).pow(2).mean();
}

torch::Tensor ReferenceL2(const torch::Tensor& mu, const torch::Tensor& mu_ref) {
  return (mu - mu_ref).pow(2).sum(-1).mean();
}

torch::Tensor SampleLogProb(const torch::Tensor& x, const torch::Tensor& mu,
                            const torch::Tensor& log_std, const PlanScaleSpread& spread) {
  if (!spread.along_plan_ratio) {
    return spread.std > 0.0
               ? ScaledPlanLogProb(x, mu, log_std, spread.direction.detach(), spread.std)
               : GaussianLogProb(x, mu, log_std);
  }
  torch::Tensor log_prob = AlongPlanLogProb(x, mu, log_std, spread.direction.detach(), spread.std);
  if (spread.lateral_std > 0.0) {
    const torch::Tensor centre =
        spread.lateral_centre_offset.defined() ? mu + spread.lateral_centre_offset.detach() : mu;
    log_prob = log_prob + AlongPlanLogProb(x, centre, log_std, spread.lateral_direction.detach(),
                                           spread.lateral_std);
  }
  return log_prob;
}

GrpoTerms GrpoLoss(const torch::Tensor& samples, const torch::Tensor& mu,
                   const torch::Tensor& log_std, const torch::Tensor& mu_ref,
                   const torch::Tensor& old_log_prob, const torch::Tensor& rewards,
                   const GrpoCoefficients& c, const PlanScaleSpread& spread) {
  const torch::Tensor advantage =
      ReverseCumulativeAdvantage(GroupRelativeRewards(rewards, c.std_floor)).detach();
  const torch::Tensor ratio =
      torch::exp(SampleLogProb(samples, mu, log_std, spread) - old_log_prob.detach());
  GrpoTerms t;
  t.objective = ClippedObjective(ratio, advantage, c.clip_eps).mean();
  t.clip_fraction = ((ratio.detach() - 1.0).abs() > c.clip_eps).to(torch::kFloat).mean();
  if (spread.std > 0.0) {
    // The sampling distribution's own: the NLL of the reference mean under it (the KL term's
    // definition, GaussianKlToReference, with its covariance) and its entropy, the head's plus
    // 0.5 log c of the rank-one widening (ScaledPlanLogProb).
    const torch::Tensor direction = spread.direction.detach();
    t.kl = (-ScaledPlanLogProb(mu_ref.detach(), mu, log_std, direction, spread.std)).mean();
    const torch::Tensor c =
        RankOneDeterminantFactor(torch::exp(-2.0 * log_std), direction, spread.std);
    t.entropy = (GaussianEntropy(log_std) + 0.5 * torch::log(c)).mean();
  } else {
    t.kl = GaussianKlToReference(mu_ref.detach(), mu, log_std).mean();
    t.entropy = GaussianEntropy(log_std).mean();
  }
  t.reference = ReferenceL2(mu, mu_ref.detach());
  t.loss = -t.objective + c.kl * t.kl + c.reference * t.reference - c.entropy * t.entropy;
  return t;
}

}  // namespace wrft::model
