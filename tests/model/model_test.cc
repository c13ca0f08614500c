// WorldRFT in LibTorch: shapes, gradients and the frozen geometry slot, losses and GRPO math by
// hand, camera projection against core, refinement step size, a real overfitting run, and
// checkpoints.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <utility>
#include <chrono>
#include <unistd.h>
#include <cstdlib>
#include <fstream>
#include <limits>

#include "core/camera_rig.h"
#include "model/checkpoint.h"
#include "model/grpo.h"
#include "model/losses.h"
#include "model/networks.h"
#include "render/rig.h"

namespace wrft::model {
namespace {

using ::testing::HasSubstr;
using torch::indexing::Slice;

CameraLayout NavsimLayout(double scale) {
  return StitchedLayout(render::LoadRig("navsim", scale).rig);
}

// The tiny config on the NAVSIM rig, seeded, in eval mode.
WorldRft TinyInEval(uint64_t seed) {
  torch::manual_seed(seed);
  const WorldRftConfig cfg = LoadConfig("tiny");
  WorldRft model(cfg, NavsimLayout(cfg.rig_scale));
  model->eval();
  return model;
}

PlanInputs RandomInputs(const CameraLayout& layout, int batch) {
  PlanInputs in;
  in.images =
      torch::rand({batch, layout.num_views, 3, layout.view_height_px, layout.view_width_px});
  in.ego_status = torch::zeros({batch, 5});
  in.ego_status.index_put_({Slice(), 1}, 1.0);  // straight
  in.ego_status.index_put_({Slice(), 3}, 8.0);  // 8 m/s
  return in;
}

TEST(WorldRft, OutputShapesTinyAndPaper) {
  torch::manual_seed(0);
  for (const char* name : {"tiny", "paper"}) {
    const WorldRftConfig cfg = LoadConfig(name);
    const CameraLayout layout = NavsimLayout(cfg.rig_scale);
    WorldRft model(cfg, layout);
    model->eval();
    torch::NoGradGuard no_grad;
    for (int B : {1, 4}) {
      const PlanOutputs out = model->forward(RandomInputs(layout, B));
      EXPECT_EQ(out.target_mu.sizes(), (std::vector<int64_t>{B, 2})) << name;
      EXPECT_EQ(out.path.sizes(), (std::vector<int64_t>{B, cfg.path_points, 2}));
      EXPECT_EQ(out.traj.sizes(), (std::vector<int64_t>{B, cfg.traj_points, 3}));
      EXPECT_EQ(out.traj_log_std.sizes(), (std::vector<int64_t>{B, cfg.traj_points, 2}));
      EXPECT_EQ(out.latent.sizes(), (std::vector<int64_t>{B, 3 * cfg.queries_per_view, cfg.dim}));
      EXPECT_EQ(out.next_latent.sizes(), out.latent.sizes());
      EXPECT_EQ(out.semantic_logits.sizes(),
                (std::vector<int64_t>{B, cfg.num_semantic_classes, (layout.view_height_px + 3) / 4,
                                      (layout.view_width_px + 3) / 4}));
      EXPECT_EQ(out.traj_iterations.size(), static_cast<size_t>(cfg.refinement_iterations + 1));
      EXPECT_TRUE((out.target_b > 0).all().item<bool>());
    }
    if (std::string(name) == "paper") {
      EXPECT_EQ(model->feature_h, 8);
      EXPECT_EQ(model->feature_w, 32);
    }
  }
}

PlanTargets TargetsFor(WorldRft& model, const PlanInputs& in, int B) {
  const WorldRftConfig& cfg = model->config;
  PlanTargets t;
  t.traj = torch::zeros({B, cfg.traj_points, 3});
  for (int i = 0; i < cfg.traj_points; ++i) t.traj.index_put_({Slice(), i, 0}, 4.0 * (i + 1));
  t.path = torch::zeros({B, cfg.path_points, 2});
  for (int i = 0; i < cfg.path_points; ++i) t.path.index_put_({Slice(), i, 0}, 2.0 * (i + 1));
  t.path_mask = torch::ones({B, cfg.path_points});
  // Labels at 1/4 resolution, as wrft collect records them.
  t.semantic = torch::randint(0, cfg.num_semantic_classes,
                              {B, (in.images.size(3) + 3) / 4, (in.images.size(4) + 3) / 4},
                              torch::kLong);
  {
    torch::NoGradGuard no_grad;
    t.next_latent = model->EncodeLatent(torch::rand_like(in.images));
  }
  return t;
}

// weight_path scales the path's L1 inside the total and nothing else (default 1: the paper's sum).
TEST(WorldRft, PathWeightScalesOnlyThePathTermOfTheTotal) {
  torch::manual_seed(3);
  WorldRftConfig cfg = LoadConfig("tiny");
  EXPECT_EQ(cfg.weight_path, 1.0);
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  WorldRft model(cfg, layout);
  model->eval();
  torch::NoGradGuard no_grad;
  const PlanInputs in = RandomInputs(layout, 2);
  const PlanTargets tg = TargetsFor(model, in, 2);
  const PlanOutputs out = model->forward(in);
  const auto paper = Losses(out, tg, cfg);
  cfg.weight_path = 0.25;
  const auto light = Losses(out, tg, cfg);
  const double path = paper.at("path").item<double>();
  ASSERT_GT(path, 0.0);
  EXPECT_EQ(light.at("path").item<double>(), path);  // the logged term is the unweighted L1
  EXPECT_EQ(light.at("trajectory").item<double>(), paper.at("trajectory").item<double>());
  EXPECT_NEAR(paper.at("total").item<double>() - light.at("total").item<double>(),
              0.75 * cfg.weight_trajectory * path, 1e-4 * paper.at("total").item<double>());
}

TEST(WorldRft, GradientsReachEveryTrainableParameterNotTheFrozenGeometry) {
  torch::manual_seed(1);
  const WorldRftConfig cfg = LoadConfig("tiny");
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  WorldRft model(cfg, layout);
  model->FreezeGeometry();
  const PlanInputs in = RandomInputs(layout, 2);
  const PlanTargets tg = TargetsFor(model, in, 2);
  const PlanOutputs out = model->forward(in);
  torch::Tensor loss = Losses(out, tg, cfg).at("total");
  // The variance head is trained by RFT only: add a GRPO term so it is exercised too.
  const torch::Tensor mu = out.traj.narrow(-1, 0, 2);
  const torch::Tensor samples = (mu + torch::randn_like(mu)).detach();
  loss = loss + GrpoLoss(samples, mu, out.traj_log_std, mu.detach(),
                         GaussianLogProb(samples, mu, out.traj_log_std).detach(),
                         -torch::randint(0, 2, {2, cfg.traj_points}).to(torch::kFloat), {})
                    .loss;
  loss.backward();
  int checked = 0;
  for (const auto& p : model->named_parameters()) {
    if (p.key().rfind("geometry.", 0) == 0) {
      EXPECT_FALSE(p.value().requires_grad()) << p.key();
      EXPECT_FALSE(p.value().grad().defined()) << p.key() << " (frozen) received a gradient";
      continue;
    }
    ASSERT_TRUE(p.value().grad().defined()) << p.key();
    EXPECT_GT(p.value().grad().abs().sum().item<double>(), 0.0) << p.key();
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(Losses, LaplaceNllAndL1ByHand) {
  // mu = (1, 2), b = (0.5, 2), y = (2, 0): log(1) + 1 / 0.5 + log(4) + 2 / 2 = 3 + log 4.
  const auto nll = LaplaceNll(torch::tensor({{1.0, 2.0}}), torch::tensor({{0.5, 2.0}}),
                              torch::tensor({{2.0, 0.0}}));
  EXPECT_NEAR(nll.item<double>(), 3.0 + std::log(4.0), 1e-6);
  // Masked L1: only the first point counts: (|1 - 0| + |2 - 1|) / 2 = 1.
  const auto l1 = MaskedL1(torch::tensor({{{1.0, 2.0}, {9.0, 9.0}}}),
                           torch::tensor({{{0.0, 1.0}, {0.0, 0.0}}}), torch::tensor({{1.0, 0.0}}));
  EXPECT_NEAR(l1.item<double>(), 1.0, 1e-6);
}

TEST(Losses, SpeedChangeWeightsCountBrakingFramesMoreByHand) {
  // Three frames at 10 m/s over 4 s: cruising (40 m), braking to 35 m, stopping within 15 m.
  torch::Tensor ego_status = torch::zeros({3, 5});
  ego_status.select(1, 3).fill_(10.0);
  torch::Tensor traj = torch::zeros({3, 8, 3});
  traj.index_put_({0, 7, 0}, 40.0);
  traj.index_put_({1, 7, 0}, 35.0);
  traj.index_put_({2, 7, 0}, 15.0);
  const torch::Tensor w = SpeedChangeWeights(ego_status, traj, 4.0, 4.0);
  EXPECT_NEAR(w[0].item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(w[1].item<double>(), 1.0 + 4.0 * 0.5, 1e-6);
  EXPECT_NEAR(w[2].item<double>(), 5.0, 1e-6);  // capped at 10 m of change
  // The trajectory term becomes the weighted mean: errors of 1, 0 and 3 m on the three frames
  // give (1 * 1 + 3 * 0 + 5 * 3) / (1 + 3 + 5) with the weights, 4 / 3 without.
  const auto errors = torch::tensor({1.0, 0.0, 3.0}).view({3, 1, 1}).expand({3, 8, 3});
  const torch::Tensor pred = traj + errors;
  const torch::Tensor weight = w.unsqueeze(1).expand({3, 8});
  EXPECT_NEAR(MaskedL1(pred, traj, weight).item<double>(), 16.0 / 9.0, 1e-5);
  EXPECT_NEAR(MaskedL1(pred, traj, torch::ones({3, 8})).item<double>(), 4.0 / 3.0, 1e-5);
}

TEST(Losses, TurnWeightsCountCurvesMoreByHand) {
  // Three frames ending 0, 2.5 m left and 10 m right of the straight line ahead.
  torch::Tensor traj = torch::zeros({3, 8, 3});
  traj.index_put_({1, 7, 1}, 2.5);
  traj.index_put_({2, 7, 1}, -10.0);
  const torch::Tensor w = TurnWeights(traj, 4.0);
  EXPECT_NEAR(w[0].item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(w[1].item<double>(), 1.0 + 4.0 * 0.5, 1e-6);
  EXPECT_NEAR(w[2].item<double>(), 5.0, 1e-6);  // capped at 5 m to the side
}

TEST(Losses, CrossTrackErrorIsThePartAcrossTheExpertsDirection) {
  // Poses: one heading +x, one heading +y (a left turn's end), each predicted 1 m ahead of where
  // it is (along) and 0.5 m to its left (across).
  torch::Tensor gt = torch::zeros({1, 2, 3});
  gt.index_put_({0, 1, 0}, 10.0);
  gt.index_put_({0, 1, 1}, 5.0);
  gt.index_put_({0, 1, 2}, M_PI / 2);
  torch::Tensor pred = gt.clone();
  pred.index_put_({0, 0, 0}, 1.0);   // +x is along for the first
  pred.index_put_({0, 0, 1}, 0.5);   // +y across
  pred.index_put_({0, 1, 1}, 6.0);   // +y is along for the second
  pred.index_put_({0, 1, 0}, 9.5);   // -x is its left
  const torch::Tensor ct = CrossTrackError(pred, gt);
  EXPECT_NEAR(ct[0][0].item<double>(), 0.5, 1e-6);
  EXPECT_NEAR(ct[0][1].item<double>(), 0.5, 1e-6);
  // A pose heading 30 degrees left: an error of (1, 0) has 1 x sin(30) = 0.5 m across it.
  torch::Tensor gt30 = torch::zeros({1, 1, 3});
  gt30.index_put_({0, 0, 2}, M_PI / 6);
  torch::Tensor pred30 = gt30.clone();
  pred30.index_put_({0, 0, 0}, 1.0);
  EXPECT_NEAR(CrossTrackError(pred30, gt30)[0][0].item<double>(), 0.5, 1e-6);
  // A path along +x (3 points 2 m apart, the last masked out): an error along it costs nothing,
  // one across its full size; the masked point gives 0, the one before it reads its chord back.
  torch::Tensor path = torch::zeros({1, 4, 2});
  for (int i = 0; i < 4; ++i) path.index_put_({0, i, 0}, 2.0 * i);
  const torch::Tensor mask = torch::tensor({1.0f, 1.0f, 1.0f, 0.0f}).view({1, 4});
  const torch::Tensor along = CrossTrackError(path + torch::tensor({0.7f, 0.0f}), path, mask);
  EXPECT_NEAR(along.abs().sum().item<double>(), 0.0, 1e-6);
  const torch::Tensor across = CrossTrackError(path + torch::tensor({0.0f, -0.3f}), path, mask);
  EXPECT_NEAR(across[0][0].item<double>(), 0.3, 1e-6);
  EXPECT_NEAR(across[0][1].item<double>(), 0.3, 1e-6);
  EXPECT_NEAR(across[0][2].item<double>(), 0.3, 1e-6);
  EXPECT_NEAR(across[0][3].item<double>(), 0.0, 1e-6);
}

TEST(Grpo, AcrossPlanL2CountsOnlyTheOffsetAcrossTheReferencePath) {
  // A straight reference plan along +x, 4 points 5 m apart, and one turning left: (5, 0), then
  // 5 m per point along +y from (5, 0).
  torch::Tensor straight = torch::zeros({1, 4, 2});
  for (int j = 0; j < 4; ++j) straight.index_put_({0, j, 0}, 5.0 * (j + 1));
  // Moved 2 m along the path (faster): nothing across.
  EXPECT_NEAR(AcrossPlanL2(straight + torch::tensor({2.0f, 0.0f}), straight).item<double>(), 0.0,
              1e-10);
  // Moved 0.5 m left and 3 m along: 0.25 m^2 at every point.
  torch::Tensor mu = (straight + torch::tensor({3.0f, 0.5f})).requires_grad_(true);
  const torch::Tensor l2 = AcrossPlanL2(mu, straight);
  EXPECT_NEAR(l2.item<double>(), 0.25, 1e-6);
  l2.backward();
  // d/dy of the mean of 4 squared offsets: 2 * 0.5 / 4; nothing along x.
  EXPECT_NEAR(mu.grad()[0][1][0].item<double>(), 0.0, 1e-7);
  EXPECT_NEAR(mu.grad()[0][1][1].item<double>(), 0.25, 1e-6);
  // On the bend's second leg the path runs along +y: an offset in x is across, one in y along.
  torch::Tensor bend = torch::tensor({{{5.0f, 0.0f}, {5.0f, 5.0f}, {5.0f, 10.0f}, {5.0f, 15.0f}}});
  torch::Tensor moved = bend.clone();
  moved.index_put_({0, 3, 1}, 17.0);  // 2 m further along the last leg
  EXPECT_NEAR(AcrossPlanL2(moved, bend).item<double>(), 0.0, 1e-10);
  moved.index_put_({0, 3, 0}, 6.0);  // and 1 m to its right
  EXPECT_NEAR(AcrossPlanL2(moved, bend).item<double>(), 1.0 / 4.0, 1e-6);
  // A reference that stands has no path: 0.
  EXPECT_NEAR(AcrossPlanL2(straight, torch::zeros({1, 4, 2})).item<double>(), 0.0, 1e-10);
}

TEST(Grpo, StdFloorKeepsSmallRewardDifferencesSmall) {
  // A group of 4 one-point samples whose rewards differ by 0.1 (std 0.05): unit advantages
  // without a floor, a tenth of that under a 0.5 floor: (r - mean) / 0.5.
  const auto r = torch::tensor({{0.1}, {0.0}, {0.1}, {0.0}}, torch::kDouble);
  EXPECT_NEAR(GroupRelativeRewards(r)[0][0].item<double>(), 1.0, 1e-12);
  EXPECT_NEAR(GroupRelativeRewards(r, 0.5)[0][0].item<double>(), 0.1, 1e-12);
  EXPECT_NEAR(GroupRelativeRewards(r, 0.5)[1][0].item<double>(), -0.1, 1e-12);
  // A spread above the floor is untouched: one collision in four (std sqrt(3) / 4 = 0.433).
  const auto c = torch::tensor({{-1.0}, {0.0}, {0.0}, {0.0}}, torch::kDouble);
  EXPECT_TRUE(torch::equal(GroupRelativeRewards(c, 0.4), GroupRelativeRewards(c)));
}

TEST(Grpo, RelativeRewardsAdvantagesObjectiveKlByHand) {
  // A group of 3 samples of 4 points; sample 0 collides at points 2 and 3, sample 1 at point 3.
  const auto r = torch::tensor(
      {{0.0, 0.0, -1.0, -1.0}, {0.0, 0.0, 0.0, -1.0}, {0.0, 0.0, 0.0, 0.0}}, torch::kDouble);
  const auto rel = GroupRelativeRewards(r);
  // Points 0, 1: std 0 -> 0. Point 2: mean -1/3, std sqrt(2)/3: (-2/3) / (sqrt 2 / 3) = -sqrt 2,
  // and (1/3) / (sqrt 2 / 3) = 1 / sqrt 2 for the others. Point 3: mean -2/3, std sqrt(2)/3.
  const double s2 = std::sqrt(2.0);
  const double expected[3][4] = {{0, 0, -s2, -1 / s2}, {0, 0, 1 / s2, -1 / s2}, {0, 0, 1 / s2, s2}};
  for (int g = 0; g < 3; ++g) {
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(rel[g][j].item<double>(), expected[g][j], 1e-12) << g << j;
  }
  const auto adv = ReverseCumulativeAdvantage(rel);
  EXPECT_NEAR(adv[0][0].item<double>(), -s2 - 1 / s2, 1e-12);
  EXPECT_NEAR(adv[0][3].item<double>(), -1 / s2, 1e-12);
  EXPECT_NEAR(adv[2][2].item<double>(), 1 / s2 + s2, 1e-12);
  // Clipped objective: inside the range it is ratio * adv; outside it clips in the pessimistic
  // direction.
  const auto ratio = torch::tensor({1.1, 1.5, 0.5, 1.5}, torch::kDouble);
  const auto a = torch::tensor({2.0, 2.0, -2.0, -2.0}, torch::kDouble);
  const auto obj = ClippedObjective(ratio, a, 0.2);
  EXPECT_NEAR(obj[0].item<double>(), 2.2, 1e-12);   // inside
  EXPECT_NEAR(obj[1].item<double>(), 2.4, 1e-12);   // clipped to 1.2
  EXPECT_NEAR(obj[2].item<double>(), -1.6, 1e-12);  // clipped to 0.8 (min picks -1.6 over -1.0)
  EXPECT_NEAR(obj[3].item<double>(), -3.0, 1e-12);  // unclipped is smaller
  // KL to the reference: sigma = (1, 2), mu_ref - mu = (1, 2):
  // 0.5 (log 4 + 1 + 1 + 2 log 2 pi).
  const auto kl = GaussianKlToReference(torch::tensor({1.0, 2.0}, torch::kDouble),
                                        torch::tensor({0.0, 0.0}, torch::kDouble),
                                        torch::tensor({0.0, std::log(2.0)}, torch::kDouble));
  EXPECT_NEAR(kl.item<double>(), 0.5 * (std::log(4.0) + 2.0 + 2.0 * std::log(2.0 * M_PI)), 1e-12);
  EXPECT_NEAR(GaussianEntropy(torch::zeros({2}, torch::kDouble)).item<double>(),
              1.0 + std::log(2.0 * M_PI), 1e-12);
  EXPECT_NEAR(ReferenceL2(torch::tensor({{3.0, 4.0}}), torch::tensor({{0.0, 0.0}})).item<double>(),
              25.0, 1e-6);
}

// At the reference (mu = mu_ref, ratios 1) with every sample rewarded alike, the objective and
// the reference L2 are flat, and with KL and entropy coefficients equal the log-std gradients of
// the KL (the NLL of mu_ref) and of the entropy cancel: no parameter moves. This is why an RFT
// iteration whose groups all collide alike (or not at all) leaves the planner as it was. With
// unequal coefficients, or one sample rewarded, the gradient is not zero.
TEST(Grpo, EqualRewardsAtTheReferenceGiveNoGradient) {
  torch::manual_seed(11);
  const int64_t G = 4, T = 3;
  const auto mean = torch::randn({T, 2}, torch::kDouble) * 5.0;
  const auto samples = mean.unsqueeze(0) + 0.3 * torch::randn({G, T, 2}, torch::kDouble);
  auto gradients = [&](const GrpoCoefficients& c, const torch::Tensor& rewards) {
    const auto mu = mean.clone().requires_grad_(true);
    const auto log_std = torch::full({T, 2}, -1.5, torch::kDouble).requires_grad_(true);
    const auto mu_g = mu.unsqueeze(0).expand({G, T, 2});
    const auto ls_g = log_std.unsqueeze(0).expand({G, T, 2});
    const auto old_log_prob = SampleLogProb(samples, mu_g, ls_g, {}).detach();
    GrpoLoss(samples, mu_g, ls_g, mean.unsqueeze(0).expand({G, T, 2}), old_log_prob, rewards, c)
        .loss.backward();
    return std::pair<double, double>{mu.grad().abs().max().item<double>(),
                                     log_std.grad().abs().max().item<double>()};
  };
  const auto alike = torch::full({G, T}, -1.0, torch::kDouble);
  const auto [mu_grad, log_std_grad] = gradients(GrpoCoefficients{}, alike);
  EXPECT_LT(mu_grad, 1e-12);
  EXPECT_LT(log_std_grad, 1e-12);
  GrpoCoefficients no_entropy;
  no_entropy.entropy = 0.0;
  EXPECT_GT(gradients(no_entropy, alike).second, 1e-3);
  auto one_rewarded = alike.clone();
  one_rewarded[0].fill_(0.0);
  EXPECT_GT(gradients(GrpoCoefficients{}, one_rewarded).first, 1e-3);
}

TEST(Grpo, ClipFractionCountsThePointsWhoseRatioLeavesTheClipRange) {
  // One sample of 4 points at its mean; old log-probabilities set so that the ratios are 1.5,
  // 1.1, 0.7 and 1.0: two of four lie outside [0.8, 1.2].
  const auto zeros = torch::zeros({1, 4, 2}, torch::kDouble);
  const auto log_prob = GaussianLogProb(zeros, zeros, zeros);
  const auto ratios = torch::tensor({{1.5, 1.1, 0.7, 1.0}}, torch::kDouble);
  GrpoCoefficients c;
  c.clip_eps = 0.2;
  const GrpoTerms t = GrpoLoss(zeros, zeros, zeros, zeros, log_prob - torch::log(ratios),
                               torch::zeros({1, 4}, torch::kDouble), c);
  EXPECT_NEAR(t.clip_fraction.item<double>(), 0.5, 1e-12);
  EXPECT_FALSE(t.clip_fraction.requires_grad());
}

// Five random points of a plan drawn as mu + z v + eps (model::ScaledPlanLogProb), with each
// point's covariance written out.
struct SpreadPointsCase {
  torch::Tensor x, mu, log_std, v;  // [5, 2]
  double s = 0.4;
  torch::Tensor Sigma(int j) const {
    return torch::diag(torch::exp(2.0 * log_std[j])) + s * s * torch::outer(v[j], v[j]);
  }
};
SpreadPointsCase RandomSpreadPoints(uint64_t seed) {
  torch::manual_seed(seed);
  SpreadPointsCase c;
  c.x = torch::randn({5, 2}, torch::kDouble) * 3.0;
  c.mu = torch::randn({5, 2}, torch::kDouble);
  c.log_std = torch::randn({5, 2}, torch::kDouble) * 0.5 - 1.0;
  c.v = torch::randn({5, 2}, torch::kDouble) * 10.0;
  return c;
}

TEST(Grpo, ScaledPlanLogProbIsTheDiagonalPlusRankOneGaussianOfEachPoint) {
  // Against the 2 x 2 covariance written out, inverted and its determinant taken.
  const SpreadPointsCase c = RandomSpreadPoints(3);
  const auto& [x, mu, log_std, v, s] = c;
  const auto got = ScaledPlanLogProb(x, mu, log_std, v, s);
  for (int j = 0; j < 5; ++j) {
    const auto sigma = c.Sigma(j);
    const auto r = (x[j] - mu[j]).unsqueeze(1);
    const double maha = r.t().mm(torch::inverse(sigma)).mm(r).item<double>();
    const double expected =
        -0.5 * (maha + torch::logdet(sigma).item<double>() + 2.0 * std::log(2.0 * M_PI));
    EXPECT_NEAR(got[j].item<double>(), expected, 1e-9) << j;
  }
  // No spread: the head's own diagonal Gaussian.
  EXPECT_TRUE(torch::allclose(ScaledPlanLogProb(x, mu, log_std, v, 0.0),
                              GaussianLogProb(x, mu, log_std)));
}

TEST(Grpo, AlongPlanLogProbIsThePointsMarginalAlongItsDirectionAndMovesTheMeanOnlyAlongIt) {
  const SpreadPointsCase c = RandomSpreadPoints(5);
  const auto& [x, mu_value, log_std, v, s] = c;
  const auto mu = mu_value.clone().requires_grad_(true);
  const auto got = AlongPlanLogProb(x, mu, log_std, v, s);
  for (int j = 0; j < 5; ++j) {
    // The 1-D marginal of N(mu, D + s^2 v v^T) along u = v / |v|: N(u . mu, u^T Sigma u).
    const auto sigma = c.Sigma(j);
    const auto u = v[j] / v[j].norm();
    const double var = u.dot(sigma.mv(u)).item<double>();
    const double d = u.dot(x[j] - mu[j].detach()).item<double>();
    EXPECT_NEAR(got[j].item<double>(), -0.5 * (d * d / var + std::log(2.0 * M_PI * var)), 1e-9);
  }
  got.sum().backward();
  // The mean's gradient lies along each point's direction: nothing across it.
  for (int j = 0; j < 5; ++j) {
    const auto across = torch::stack({-v[j][1], v[j][0]});
    EXPECT_NEAR(mu.grad()[j].dot(across).item<double>(), 0.0, 1e-9) << j;
    EXPECT_GT(mu.grad()[j].norm().item<double>(), 0.0) << j;
  }
  // A point that stands gives a finite constant.
  const auto standing = AlongPlanLogProb(x, mu.detach(), log_std, torch::zeros({5, 2}, torch::kDouble), s);
  EXPECT_TRUE(torch::isfinite(standing).all().item<bool>());
}

TEST(Grpo, PlanSpeedDirectionMovesEachPointAlongItsTangentByItsArcLength) {
  // A straight plan at 5 m per point: point j moves by its own distance along x (the plan scaled).
  auto straight = torch::zeros({4, 2}, torch::kDouble);
  for (int j = 0; j < 4; ++j) straight[j][0] = 5.0 * (j + 1);
  EXPECT_TRUE(torch::allclose(PlanSpeedDirection(straight), straight));
  // A quarter circle of radius 20 m from the origin (heading +x, turning left) in 8 points: the
  // direction of point j is along the circle's tangent there, its length the arc length to it
  // (the chords' sum, within a chord's sagitta of the true arc), not the point itself.
  const double R = 20.0;
  auto arc = torch::zeros({8, 2}, torch::kDouble);
  for (int j = 0; j < 8; ++j) {
    const double phi = (M_PI / 2.0) * (j + 1) / 8.0;
    arc[j][0] = R * std::sin(phi);
    arc[j][1] = R * (1.0 - std::cos(phi));
  }
  const auto d = PlanSpeedDirection(arc);
  for (int j = 0; j < 7; ++j) {
    const double phi = (M_PI / 2.0) * (j + 1) / 8.0;
    const double len = d[j].norm().item<double>();
    EXPECT_NEAR(len, R * phi, 0.01 * R * phi) << j;
    EXPECT_NEAR(d[j][0].item<double>() / len, std::cos(phi), 1e-2) << j;
    EXPECT_NEAR(d[j][1].item<double>() / len, std::sin(phi), 1e-2) << j;
  }
  // A plan that stands still has no direction to move along.
  EXPECT_TRUE(torch::allclose(PlanSpeedDirection(torch::zeros({4, 2}, torch::kDouble)),
                              torch::zeros({4, 2}, torch::kDouble)));
}

TEST(Grpo, AStandingPlansDirectionLeansStraightAheadAMovingPlansIsItsOwn) {
  // A waiting plan: its points scatter by centimetres around the ego, some behind and to the right.
  const auto standing = torch::tensor({{0.02, -0.01}, {-0.03, -0.02}, {0.01, -0.04}, {-0.02, 0.01},
                                       {0.0, -0.03}, {-0.04, -0.02}, {0.01, 0.0}, {-0.01, -0.02}},
                                      torch::kDouble);
  const auto jitter = PlanSpeedDirection(standing);
  const auto leaned = PlanSpeedDirection(standing, 0.2);
  // By its chords alone some points would move backwards or sideways (cos < 0.5 with +x) ...
  int off_axis = 0;
  for (int j = 0; j < 8; ++j) off_axis += jitter[j][0].item<double>() < 0.5 * jitter[j].norm().item<double>();
  EXPECT_GE(off_axis, 3);
  // ... leaned, every point's direction lies within 25 degrees of straight ahead.
  for (int j = 0; j < 8; ++j) {
    const double len = leaned[j].norm().item<double>();
    EXPECT_GT(leaned[j][0].item<double>(), std::cos(25.0 * M_PI / 180.0) * len) << j;
  }
  // A moving plan (chords of 10 m) keeps its own direction bit for bit.
  auto moving = torch::zeros({4, 2}, torch::kDouble);
  for (int j = 0; j < 4; ++j) {
    moving[j][0] = 5.0 * (j + 1);
    moving[j][1] = 0.3 * (j + 1) * (j + 1);
  }
  EXPECT_TRUE(torch::equal(PlanSpeedDirection(moving, 0.2), PlanSpeedDirection(moving)));
  EXPECT_TRUE(torch::equal(PlanLateralDirection(moving, 0.2), PlanLateralDirection(moving)));
}

TEST(Grpo, BehindStartL2CostsOnlyPointsBehindTheStartAndPushesThemForwards) {
  auto forward = torch::tensor({{0.0, 0.3}, {1.0, -0.2}, {2.0, 0.0}}, torch::kDouble);
  EXPECT_EQ(BehindStartL2(forward).item<double>(), 0.0);
  auto back = torch::tensor({{-0.2, 0.1}, {-0.5, -0.4}, {0.3, 0.0}}, torch::kDouble).requires_grad_();
  const auto l = BehindStartL2(back);
  EXPECT_NEAR(l.item<double>(), (0.04 + 0.25) / 3.0, 1e-12);
  l.backward();
  const auto g = back.grad();
  // Descent moves the two points behind the start forwards (negative gradient in x), nothing else.
  EXPECT_LT(g[0][0].item<double>(), 0.0);
  EXPECT_LT(g[1][0].item<double>(), 0.0);
  EXPECT_EQ(g[2][0].item<double>(), 0.0);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(g[j][1].item<double>(), 0.0);
}

TEST(Grpo, SpeedSpreadGroupPullsTheMeanPlanTowardTheSampleThatBrakes) {
  // The mean plan drives 5 m per point; of a group drawn with a speed spread, the sample at half
  // the speed stays clear while the one at 1.5 times collides from point 2 on. One descent step
  // on the GRPO loss shortens the mean plan's last point (its gradient along x is positive).
  const int64_t T = 4;
  auto mean = torch::zeros({T, 2}, torch::kDouble);
  for (int64_t j = 0; j < T; ++j) mean[j][0] = 5.0 * (j + 1);
  const auto mu = mean.clone().requires_grad_(true);
  const auto samples = torch::stack({0.5 * mean, 1.5 * mean});
  const auto log_std = torch::full({2, T, 2}, -1.5, torch::kDouble);
  const auto direction = mean.unsqueeze(0).expand({2, T, 2});
  const double spread = 0.4;
  const auto old_log_prob =
      ScaledPlanLogProb(samples, direction, log_std, direction, spread).detach();
  const auto rewards = torch::tensor({{0.0, 0.0, 0.0, 0.0}, {0.0, 0.0, -1.0, -1.0}},
                                     torch::kDouble);
  const GrpoTerms t = GrpoLoss(samples, mu.unsqueeze(0).expand({2, T, 2}), log_std,
                               direction, old_log_prob, rewards, GrpoCoefficients{},
                               {direction, spread});
  t.loss.backward();
  EXPECT_GT(mu.grad()[T - 1][0].item<double>(), 0.0);
  // The KL (the sampling distribution's) holds the mean along the plan more loosely than across
  // it: a metre along x costs a fraction of what a metre along y does.
  auto kl_gradient = [&](int axis) {
    const auto shifted = mean.clone();
    shifted.select(1, axis).add_(1.0);
    const auto m = shifted.requires_grad_(true);
    const GrpoTerms k = GrpoLoss(samples, m.unsqueeze(0).expand({2, T, 2}), log_std, direction,
                                 old_log_prob, torch::zeros({2, T}, torch::kDouble),
                                 GrpoCoefficients{}, {direction, spread});
    k.kl.backward();
    return m.grad()[T - 1][axis].item<double>();
  };
  EXPECT_GT(kl_gradient(1), 0.0);
  EXPECT_LT(std::abs(kl_gradient(0)), 0.01 * kl_gradient(1));
  // Under the head's own Gaussian (0.22 m) the hurrying sample's last point lies 45 standard
  // deviations out: the spread is what makes such samples likely.
  const auto head_only = ScaledPlanLogProb(samples, direction, log_std, direction, 0.0);
  EXPECT_LT(head_only[1][T - 1].item<double>(), old_log_prob[1][T - 1].item<double>() - 100.0);
}

TEST(Grpo, LateralSpreadGroupPullsTheMeanPlanTowardTheSampleThatKeepsLeft) {
  // A straight 8-point plan along +x: the lateral direction is the left normal (+y) ramped over
  // the first half of the points, 0 where a plan stands.
  const int64_t T = 8;
  auto mean = torch::zeros({T, 2}, torch::kDouble);
  for (int64_t j = 0; j < T; ++j) mean[j][0] = 5.0 * (j + 1);
  const auto lateral = PlanLateralDirection(mean);
  const double ramp[T] = {0.25, 0.5, 0.75, 1, 1, 1, 1, 1};
  for (int64_t j = 0; j < T; ++j) {
    EXPECT_NEAR(lateral[j][0].item<double>(), 0.0, 1e-9) << j;
    EXPECT_NEAR(lateral[j][1].item<double>(), ramp[j], 1e-9) << j;
  }
  EXPECT_NEAR(PlanLateralDirection(torch::zeros({T, 2}, torch::kDouble)).abs().max().item<double>(),
              0.0, 1e-12);
  // A group of two: 1 m to the left stays on the road, 1 m to the right leaves it from point 2
  // on. The objective's gradient (ratios along and across the plan) points left at every point
  // and has nothing along the plan: an ascent step on J moves the mean plan left.
  const auto mu = mean.clone().requires_grad_(true);
  const auto samples = torch::stack({mean + lateral, mean - lateral});
  const auto log_std = torch::full({2, T, 2}, -1.5, torch::kDouble);
  const auto speed = PlanSpeedDirection(mean).unsqueeze(0).expand({2, T, 2});
  const auto side = lateral.unsqueeze(0).expand({2, T, 2});
  const auto m2 = mean.unsqueeze(0).expand({2, T, 2});
  const auto old_log_prob = (AlongPlanLogProb(samples, m2, log_std, speed, 0.4) +
                             AlongPlanLogProb(samples, m2, log_std, side, 0.5))
                                .detach();
  auto rewards = torch::zeros({2, T}, torch::kDouble);
  rewards.index_put_({1, torch::indexing::Slice(2, T)}, -1.0);
  PlanScaleSpread spread{speed, 0.4, true, side, 0.5};
  const GrpoTerms t = GrpoLoss(samples, mu.unsqueeze(0).expand({2, T, 2}), log_std, m2,
                               old_log_prob, rewards, GrpoCoefficients{}, spread);
  t.objective.backward();  // the objective alone: J rises as the mean moves left
  for (int64_t j = 0; j < T; ++j) {
    EXPECT_GT(mu.grad()[j][1].item<double>(), 0.0) << j;
    EXPECT_NEAR(mu.grad()[j][0].item<double>(), 0.0, 1e-9) << j;
  }
  // Without the lateral spread the same group gives no credit across: the ratios are along only.
  const auto mu2 = mean.clone().requires_grad_(true);
  const GrpoTerms along = GrpoLoss(samples, mu2.unsqueeze(0).expand({2, T, 2}), log_std, m2,
                                   AlongPlanLogProb(samples, m2, log_std, speed, 0.4).detach(),
                                   rewards, GrpoCoefficients{}, {speed, 0.4, true});
  along.objective.backward();
  EXPECT_NEAR(mu2.grad().abs().max().item<double>(), 0.0, 1e-9);
}

TEST(Grpo, AcrossMarginalOfASampleReTimedAlongABendIsCentredOnItsReTimedPoint) {
  // A plan turning left on a circle of radius 15 m (5 m per point), and a sample driven along the
  // same path at 3 % of its speed (z = -0.97), shifted 0.2 m left: its points lie up to about
  // 20 m behind the mean's along the bend. About mu, the across marginal reads that as metres
  // across the mean point's normal (wrft rft's seed-18 overflow, model/weights/README.md stage AK);
  // about the re-timed point (lateral_centre_offset) it reads the 0.2 m shift the sample drew.
  const int64_t T = 8;
  const double radius = 15.0;
  auto mean = torch::zeros({T, 2}, torch::kDouble);
  for (int64_t j = 0; j < T; ++j) {
    const double angle = 5.0 * (j + 1) / radius;
    mean[j][0] = radius * std::sin(angle);
    mean[j][1] = radius * (1.0 - std::cos(angle));
  }
  auto retimed = torch::zeros({T, 2}, torch::kDouble);
  for (int64_t j = 0; j < T; ++j) {
    const double angle = 0.03 * 5.0 * (j + 1) / radius;
    retimed[j][0] = radius * std::sin(angle);
    retimed[j][1] = radius * (1.0 - std::cos(angle));
  }
  const auto lateral = PlanLateralDirection(mean);
  const auto sample = (retimed + 0.2 * lateral).unsqueeze(0);
  const auto log_std = torch::full({1, T, 2}, -1.5, torch::kDouble);
  const auto speed = PlanSpeedDirection(mean).unsqueeze(0);
  PlanScaleSpread about_mu{speed, 0.4, true, lateral.unsqueeze(0), 0.3};
  PlanScaleSpread about_retimed = about_mu;
  about_retimed.lateral_centre_offset = (retimed - mean).unsqueeze(0);
  const auto m = mean.unsqueeze(0);
  const auto across_mu = SampleLogProb(sample, m, log_std, about_mu) -
                         AlongPlanLogProb(sample, m, log_std, speed, 0.4);
  const auto across_retimed = SampleLogProb(sample, m, log_std, about_retimed) -
                              AlongPlanLogProb(sample, m, log_std, speed, 0.4);
  // The last point: 0.2 m across under N(0, 0.22^2 + 0.3^2) is about -0.4; about mu it is hundreds
  // of nats down.
  EXPECT_GT(across_retimed[0][T - 1].item<double>(), -1.0);
  EXPECT_LT(across_mu[0][T - 1].item<double>(), -100.0);
  // Moving the mean 0.1 m sideways changes the centred ratio by a bounded factor, not e^tens.
  const auto moved = m + 0.1 * lateral.unsqueeze(0);
  auto largest_log_ratio = [&](const PlanScaleSpread& spread) {
    return (SampleLogProb(sample, moved, log_std, spread) -
            SampleLogProb(sample, m, log_std, spread))
        .abs()
        .max()
        .item<double>();
  };
  EXPECT_LT(largest_log_ratio(about_retimed), 2.0);
  EXPECT_GT(largest_log_ratio(about_mu), 10.0);
}

TEST(Projection, PointAheadHitsTheFrontColumnCoreProjectsAndBehindIsMasked) {
  const CameraLayout layout = NavsimLayout(0.25);
  const int front = 1;
  const Camera& cam = layout.rig.cameras[front];
  const auto points = torch::tensor({{{10.0, 0.0, 0.0}, {-10.0, 0.0, 0.0}}}, torch::kDouble);
  const Projection p = ProjectToCameras(layout, points);
  const auto core = ProjectEgoPoint(cam, {10.0, 0.0, 0.0});
  ASSERT_TRUE(core.has_value() && core->in_image);
  EXPECT_NEAR(p.uv[0][0][front][0].item<double>(), core->u_px, 1e-9);
  EXPECT_NEAR(p.uv[0][0][front][1].item<double>(), core->v_px, 1e-9);
  EXPECT_TRUE(p.valid[0][0][front].item<bool>());
  // The feature column at stride 32 of the stitched view.
  const double gx = p.grid[0][0][front][0].item<double>();
  const double column = ((gx + 1.0) * layout.view_width_px / 2.0 - 0.5 + 0.5) / 32.0 - 0.5;
  EXPECT_NEAR(column, (layout.x0_px[front] + core->u_px + 0.5) / 32.0 - 0.5, 1e-9);
  for (int c = 0; c < 3; ++c) EXPECT_FALSE(p.valid[0][1][c].item<bool>()) << "behind, camera " << c;
}

// One random sample (seed 5) and a copy whose ego status holds `value` in `column`.
std::pair<PlanInputs, PlanInputs> InputsAndEgoStatusChange(const CameraLayout& layout, int column,
                                                           double value) {
  torch::manual_seed(5);
  const PlanInputs in = RandomInputs(layout, 1);
  PlanInputs changed = in;
  changed.ego_status = in.ego_status.clone();
  changed.ego_status.index_put_({0, column}, value);
  return {in, changed};
}

TEST(WorldRft, WithoutTheAccelerationInputThePlanIgnoresIt) {
  WorldRftConfig cfg = LoadConfig("tiny");
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  const auto [in, braking] = InputsAndEgoStatusChange(layout, 4, -3.0);
  for (bool use : {true, false}) {
    cfg.ego_acceleration_input = use;
    torch::manual_seed(6);
    WorldRft model(cfg, layout);
    model->eval();
    torch::NoGradGuard no_grad;
    const double change =
        (model->forward(in).traj - model->forward(braking).traj).abs().max().item<double>();
    if (use) {
      EXPECT_GT(change, 1e-4);
    } else {
      EXPECT_EQ(change, 0.0);
    }
  }
  // The field is saved with the config and read back.
  cfg.ego_acceleration_input = false;
  EXPECT_FALSE(ParseConfigYaml(ConfigToYaml(cfg), "test").ego_acceleration_input);
}

// Without the speed input, two ego speeds change the unrefined trajectory only through its
// constant-speed prior: the first iteration's poses differ by the speed difference times each
// pose's time along x, and not at all across or in yaw. With it, the residuals change too.
TEST(WorldRft, WithoutTheSpeedInputOnlyThePriorReadsTheSpeed) {
  WorldRftConfig cfg = LoadConfig("tiny");
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  const auto [in, faster] = InputsAndEgoStatusChange(layout, 3, 25.0);
  const double dv_mps = 25.0 - in.ego_status[0][3].item<double>();
  const torch::Tensor times =
      torch::arange(1, cfg.traj_points + 1, torch::kFloat32) * cfg.traj_interval_s;
  for (bool use : {true, false}) {
    cfg.ego_speed_input = use;
    torch::manual_seed(6);
    WorldRft model(cfg, layout);
    model->eval();
    torch::NoGradGuard no_grad;
    const torch::Tensor slow = model->forward(in).traj_iterations.front()[0];
    const torch::Tensor fast = model->forward(faster).traj_iterations.front()[0];  // [T, 3]
    const torch::Tensor residual_change = (fast - slow).select(1, 0) - dv_mps * times;
    const double across = (fast - slow).narrow(1, 1, 2).abs().max().item<double>();
    if (use) {
      EXPECT_GT(residual_change.abs().max().item<double>() + across, 1e-4);
    } else {
      EXPECT_LT(residual_change.abs().max().item<double>(), 1e-4);
      EXPECT_EQ(across, 0.0);
    }
  }
  cfg.ego_speed_input = false;
  EXPECT_FALSE(ParseConfigYaml(ConfigToYaml(cfg), "test").ego_speed_input);
  EXPECT_TRUE(ParseConfigYaml(ConfigToYaml(LoadConfig("tiny")), "test").ego_speed_input);

  // A checkpoint with the input initialises a model without it (wrft train --init: no parameter
  // depends on the field, every one is copied); a strict load names the field.
  torch::manual_seed(7);
  WorldRft with_speed(LoadConfig("tiny"), layout);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("wrft_speed_input_" + std::to_string(getpid()) + ".ckpt"))
                               .string();
  SaveCheckpoint(path, with_speed);
  WorldRft without_speed(cfg, layout);
  try {
    LoadCheckpointInto(path, without_speed);
    ADD_FAILURE() << "a checkpoint with another ego_speed_input loaded strictly";
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("ego_speed_input"));
  }
  InitFromCheckpoint(path, without_speed);
  EXPECT_FALSE(without_speed->config.ego_speed_input);
  const auto copied = without_speed->named_parameters();
  for (const auto& p : with_speed->named_parameters())
    EXPECT_TRUE(torch::equal(p.value(), copied[p.key()])) << p.key();
  std::filesystem::remove(path);
}

TEST(WorldRft, PosesAlongPathFollowACircleAndExtendItsEnd) {
  // A path of 50 points 2 m apart on a left-hand circle of radius 20 m through the ego origin.
  const double radius_m = 20.0;
  torch::Tensor path = torch::zeros({1, 50, 2}, torch::kFloat64);
  for (int k = 0; k < 50; ++k) {
    const double angle = 2.0 * (k + 1) / radius_m;
    path.index_put_({0, k, 0}, radius_m * std::sin(angle));
    path.index_put_({0, k, 1}, radius_m * (1.0 - std::cos(angle)));
  }
  const torch::Tensor arc = torch::tensor({{0.0, 10.0, 31.0, 150.0}}, torch::kFloat64);
  const torch::Tensor poses = PosesAlongPath(path, arc);
  ASSERT_EQ(poses.sizes(), (std::vector<int64_t>{1, 4, 3}));
  EXPECT_NEAR(poses[0][0][0].item<double>(), 0.0, 1e-12);
  EXPECT_NEAR(poses[0][0][1].item<double>(), 0.0, 1e-12);
  for (int t : {1, 2}) {
    // On the circle within the sagitta of a 2 m chord (2.5 cm), and the chord's heading within
    // half a segment's turn (0.05 rad) of the tangent.
    const double s = arc[0][t].item<double>();
    const double x = poses[0][t][0].item<double>(), y = poses[0][t][1].item<double>();
    EXPECT_NEAR(std::hypot(x, y - radius_m), radius_m, 0.026) << "arc " << s;
    EXPECT_NEAR(poses[0][t][2].item<double>(), s / radius_m, 0.051) << "arc " << s;
    EXPECT_GT(y, 0.0);  // left of the ego: the bend is in the prior
  }
  // Past the path's end (about 99.9 m of chords): the last segment extended.
  const torch::Tensor last = path[0][49], before = path[0][48];
  const torch::Tensor direction = (last - before) / (last - before).norm();
  const torch::Tensor offset = poses[0][3].narrow(0, 0, 2) - last;
  EXPECT_NEAR((offset[0] * direction[1] - offset[1] * direction[0]).item<double>(), 0.0, 1e-9);
  EXPECT_GT((offset * direction).sum().item<double>(), 40.0);
  // Repeated points (zero-length segments) give finite poses.
  torch::Tensor repeated = torch::zeros({1, 3, 2}, torch::kFloat64);
  repeated.index_put_({0, 2, 0}, 2.0);
  EXPECT_TRUE(torch::isfinite(PosesAlongPath(repeated, torch::tensor({{0.0, 1.0, 5.0}},
                                                                     torch::kFloat64)))
                  .all()
                  .item<bool>());
}

TEST(WorldRft, PathPriorPutsTheUnrefinedTrajectoryOnThePredictedPath) {
  WorldRftConfig cfg = LoadConfig("tiny");
  cfg.refinement_iterations = 0;
  cfg.trajectory_prior = "path";
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  torch::manual_seed(8);
  WorldRft model(cfg, layout);
  model->eval();
  torch::NoGradGuard no_grad;
  for (auto& p : model->traj_head->parameters()) p.zero_();
  const PlanInputs in = RandomInputs(layout, 2);
  const PlanOutputs out = model->forward(in);
  const torch::Tensor times = torch::arange(1, cfg.traj_points + 1, torch::kFloat32) *
                              cfg.traj_interval_s;
  const torch::Tensor arc = in.ego_status.select(1, 3).unsqueeze(1).clamp_min(0.0) * times;
  EXPECT_TRUE(torch::allclose(out.traj, PosesAlongPath(out.path, arc), 1e-5, 1e-5));
  // The straight prior does not follow the (random, curved) path.
  cfg.trajectory_prior = "straight";
  torch::manual_seed(8);
  WorldRft straight(cfg, layout);
  straight->eval();
  for (auto& p : straight->traj_head->parameters()) p.zero_();
  const PlanOutputs out_straight = straight->forward(in);
  EXPECT_TRUE(torch::allclose(out_straight.path, out.path));
  EXPECT_EQ(out_straight.traj.select(2, 1).abs().max().item<double>(), 0.0);
  EXPECT_GT((out_straight.traj - out.traj).abs().max().item<double>(), 1e-3);
  // Saved with the config; a path prior without a path is refused.
  EXPECT_EQ(ParseConfigYaml(ConfigToYaml(cfg), "test").trajectory_prior, "straight");
  cfg.trajectory_prior = "path";
  EXPECT_EQ(ParseConfigYaml(ConfigToYaml(cfg), "test").trajectory_prior, "path");
  cfg.use_path = false;
  EXPECT_THROW(cfg.ValidateOrThrow(), ConfigError);
  cfg.trajectory_prior = "bezier";
  cfg.use_path = true;
  EXPECT_THROW(cfg.ValidateOrThrow(), ConfigError);
}

TEST(WorldRft, RefinementMovesOutputsByAlphaTimesDelta) {
  WorldRftConfig cfg = LoadConfig("tiny");
  cfg.refinement_iterations = 1;
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  torch::manual_seed(5);
  const PlanInputs in = RandomInputs(layout, 1);
  auto step = [&](double alpha) {
    cfg.refinement_alpha = alpha;
    torch::manual_seed(6);  // identical weights
    WorldRft model(cfg, layout);
    model->eval();
    torch::NoGradGuard no_grad;
    const PlanOutputs out = model->forward(in);
    return (out.traj_iterations[1] - out.traj_iterations[0]).to(torch::kDouble);
  };
  const torch::Tensor d1 = step(0.1), d2 = step(0.2);
  EXPECT_GT(d1.abs().max().item<double>(), 0.0);
  // delta is computed from the pre-update state, so the step is alpha * delta: doubling alpha
  // doubles it (float rounding aside: a few ulps of positions of tens of metres).
  // The differences are of float positions up to 32 m (8 m/s over 4 s): 4 float ulps of 40 m.
  EXPECT_LT((d2 - 2.0 * d1).abs().max().item<double>(),
            4.0 * std::numeric_limits<float>::epsilon() * 40.0);
}

TEST(WorldRft, OverfitsEightFixedSamples) {
  torch::manual_seed(7);
  torch::set_num_threads(2);
  const WorldRftConfig cfg = LoadConfig("tiny");
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  WorldRft model(cfg, layout);
  model->FreezeGeometry();
  PlanInputs in = RandomInputs(layout, 8);
  PlanTargets tg = TargetsFor(model, in, 8);
  // Different targets per sample, tied to its speed input.
  for (int b = 0; b < 8; ++b) {
    in.ego_status.index_put_({b, 3}, 2.0 + b);
    tg.traj.index_put_({b}, tg.traj[b] * (0.25 + 0.1 * b));
  }
  tg.next_latent = torch::Tensor();  // the world model target moves with training; keep it out
  // Learnable labels: sky above the horizon row, road below (random labels would be noise).
  tg.semantic = torch::zeros_like(tg.semantic);
  tg.semantic.index_put_({Slice(), Slice(0, tg.semantic.size(1) / 2)}, 11);
  torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(1e-3));
  double first = 0.0, last = 0.0;
  for (int it = 0; it < 300; ++it) {
    opt.zero_grad();
    torch::Tensor loss = Losses(model->forward(in), tg, cfg).at("total");
    loss.backward();
    opt.step();
    if (it == 0) first = loss.item<double>();
    last = loss.item<double>();
  }
  EXPECT_LT(last, 0.1 * first) << "first " << first << " last " << last;
}

TEST(Checkpoint, RoundTripBitForBitAndClearErrors) {
  torch::manual_seed(8);
  const WorldRftConfig cfg = LoadConfig("tiny");
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  WorldRft model(cfg, layout);
  model->eval();
  const std::string path = (std::filesystem::temp_directory_path() / "wrft_test.ckpt").string();
  SaveCheckpoint(path, model);
  WorldRft loaded = LoadCheckpoint(path, layout);
  const PlanInputs in = RandomInputs(layout, 2);
  torch::NoGradGuard no_grad;
  model->FreezeGeometry();
  EXPECT_TRUE(torch::equal(model->forward(in).traj, loaded->forward(in).traj));
  WorldRftConfig other = cfg;
  other.dim = 32;
  WorldRft different(other, layout);
  try {
    LoadCheckpointInto(path, different);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("another config: dim: 64 (checkpoint) vs 32"));
  }
  const std::string corrupt = path + ".corrupt";
  {
    std::ifstream src(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(src)), {});
    std::ofstream(corrupt, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  try {
    LoadCheckpoint(corrupt, layout);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("truncated or corrupt"));
  }
  // 64 flipped bytes inside the weights: the archive still reads, the checksum does not match.
  const std::string flipped = path + ".flipped";
  {
    std::ifstream src(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(src)), {});
    const size_t at = bytes.size() * 6 / 10;
    for (size_t i = at; i < at + 64; ++i) bytes[i] = static_cast<char>(~bytes[i]);
    std::ofstream(flipped, std::ios::binary) << bytes;
  }
  try {
    LoadCheckpoint(flipped, layout);
    FAIL() << "flipped weights loaded";
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("do not match their checksum"));
  }
  // Not a regular file: one clear error instead of a read that blocks (a FIFO) or fails oddly.
  try {
    LoadCheckpoint(std::filesystem::temp_directory_path().string(), layout);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a regular file"));
  }
  EXPECT_THROW(LoadCheckpoint("/nonexistent.ckpt", layout), CheckpointError);
  // The same config rendered at another scale: the layout check names the cause.
  WorldRft wider(cfg, NavsimLayout(cfg.rig_scale * 2));
  try {
    LoadCheckpointInto(path, wider);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("this rig layout gives"));
  }
}

// Hostile checkpoints: a fixed-seed run of mutated copies (bit flips, random bytes, truncation,
// spliced ranges anywhere in the file). Each load ends in CheckpointError naming the file, or
// loads weights bit-equal to the original (a mutation in bytes no tensor reads); never another
// exception, a crash, different weights, or a hang. WRFT_FUZZ_CHECKPOINTS overrides the count.
TEST(Checkpoint, MutatedFilesLoadTheSameWeightsOrFailNamingTheFile) {
  torch::manual_seed(9);
  const WorldRftConfig cfg = LoadConfig("tiny");
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  WorldRft model(cfg, layout);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("wrft_ckpt_fuzz_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string original = (dir / "original.ckpt").string();
  SaveCheckpoint(original, model);
  std::string bytes;
  {
    std::ifstream src(original, std::ios::binary);
    bytes.assign((std::istreambuf_iterator<char>(src)), {});
  }
  std::vector<torch::Tensor> want;
  for (const auto& p : model->parameters()) want.push_back(p.detach().clone());
  const char* env = std::getenv("WRFT_FUZZ_CHECKPOINTS");
  const int count = env ? std::max(1, std::atoi(env)) : 150;
  std::mt19937_64 rng(20261217);
  int rejected = 0, loaded = 0;
  for (int i = 0; i < count; ++i) {
    std::string m = bytes;
    const int ops = 1 + static_cast<int>(rng() % 3);
    for (int o = 0; o < ops && !m.empty(); ++o) {
      const size_t at = rng() % m.size();
      switch (rng() % 4) {
        case 0: m[at] = static_cast<char>(m[at] ^ (1 << (rng() % 8))); break;
        case 1: m[at] = static_cast<char>(rng() % 256); break;
        case 2: m.resize(at); break;
        default: {
          const size_t len = 1 + rng() % std::min<size_t>(m.size() - at, 4096);
          m.insert(rng() % (m.size() + 1), m.substr(at, len));
        }
      }
    }
    const std::string path = (dir / ("mutant_" + std::to_string(i) + ".ckpt")).string();
    std::ofstream(path, std::ios::binary) << m;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      WorldRft got = LoadCheckpoint(path, layout);
      const auto params = got->parameters();
      ASSERT_EQ(params.size(), want.size());
      for (size_t k = 0; k < want.size(); ++k)
        ASSERT_TRUE(torch::equal(params[k], want[k])) << "mutant " << i << " loaded other weights";
      ++loaded;
    } catch (const CheckpointError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path)) << "mutant " << i;
      ++rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutant " << i << ": not a CheckpointError: " << e.what();
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
    std::filesystem::remove(path);
  }
  std::cerr << "checkpoint fuzz: " << count << " mutants, " << rejected << " rejected, " << loaded
            << " loaded the original weights\n";
  EXPECT_GT(rejected, count / 2);
  std::filesystem::remove_all(dir);
}

// Imitation weights load into an RFT config whose loss and GRPO coefficients differ, and the
// optimizer state travels with the checkpoint (a training run resumes exactly).
TEST(Checkpoint, TrainingOnlyFieldsDifferAndOptimizerStateRoundTrips) {
  torch::manual_seed(9);
  const WorldRftConfig cfg = LoadConfig("tiny");
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  WorldRft model(cfg, layout);
  torch::optim::AdamW opt(model->parameters(), torch::optim::AdamWOptions(1e-3));
  const PlanInputs in = RandomInputs(layout, 2);
  opt.zero_grad();
  Losses(model->forward(in), TargetsFor(model, in, 2), cfg).at("total").backward();
  opt.step();
  const std::string path = (std::filesystem::temp_directory_path() / "wrft_test_opt.ckpt").string();
  SaveCheckpoint(path, model, &opt, 17);
  WorldRftConfig rft = cfg;
  rft.kl_coef = 0.3;
  rft.entropy_coef = 0.0;
  rft.weight_semantic = 0.5;
  WorldRft loaded(rft, layout);
  EXPECT_NO_THROW(LoadCheckpointInto(path, loaded));
  EXPECT_EQ(loaded->config.kl_coef, 0.3);
  torch::optim::AdamW opt2(loaded->parameters(), torch::optim::AdamWOptions(1e-3));
  EXPECT_EQ(LoadOptimizerState(path, opt2), 17);
  // The same next step from the restored state as from the original (same targets, every loss).
  const PlanTargets tg = TargetsFor(model, in, 2);
  for (auto* o : {&opt, &opt2}) {
    WorldRft& m = o == &opt ? model : loaded;
    o->zero_grad();
    Losses(m->forward(in), tg, cfg).at("total").backward();
    o->step();
  }
  const auto a = model->named_parameters(), b = loaded->named_parameters();
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(torch::equal(a[i].value(), b[i].value())) << a[i].key();
  }
}

TEST(Config, BadFieldsAreNamed) {
  try {
    ParseConfigYaml("resnet_depth: 20\n", "cfg.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cfg.yaml: WorldRftConfig.resnet_depth must be 18, 34 or 50"));
  }
  EXPECT_THROW(ParseConfigYaml("dimm: 3\n", "cfg.yaml"), ConfigError);
  EXPECT_EQ(ConfigToYaml(ParseConfigYaml(ConfigToYaml(WorldRftConfig()), "x")),
            ConfigToYaml(WorldRftConfig()));
}

}  // namespace
}  // namespace wrft::model

namespace wrft::model {
namespace {

TEST(WorldRft, TorchScriptGeometryEncoderPlugsInFrozen) {
  // A TorchScript module written here (no Python): average-pooled colour tokens times a weight.
  torch::jit::Module script("ToyGeometry");
  script.register_parameter("w", torch::randn({3, 32}), false);
  script.define(R"(
def forward(self, x):
    b = x.size(0)
    h = x.size(2) // 32
    w = x.size(3) // 32
    t = x.reshape([b, 3, h, 32, w, 32]).mean([3, 5]).flatten(2).transpose(1, 2)
    return torch.matmul(t, self.w)
)");
  const std::string path =
      (std::filesystem::temp_directory_path() / "wrft_toy_geometry.pt").string();
  script.save(path);
  WorldRftConfig cfg = LoadConfig("tiny");
  cfg.geometry_encoder = path;
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  WorldRft model(cfg, layout);
  const PlanInputs in = RandomInputs(layout, 2);
  const PlanOutputs out = model->forward(in);
  EXPECT_EQ(out.traj.sizes(), (std::vector<int64_t>{2, cfg.traj_points, 3}));
  out.traj.sum().backward();
  EXPECT_TRUE(model->geometry_projection->weight.grad().defined());
  for (const auto& p : model->geometry_script.parameters()) EXPECT_FALSE(p.grad().defined());
  cfg.geometry_encoder = "/nonexistent/geometry.pt";
  try {
    WorldRft broken(cfg, layout);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("geometry encoder '/nonexistent/geometry.pt': cannot load"));
  }
}

// Depth pretraining reaches every stage of the geometry encoder whose stride-32 tokens the world
// encoder fuses (the depth head reads all of them).
TEST(GeometryEncoder, DepthLossReachesEveryStage) {
  torch::manual_seed(3);
  GeometryEncoder g(32);
  const torch::Tensor images = torch::rand({2, 3, 64, 256});
  const torch::Tensor depth = 5.0 + 20.0 * torch::rand({2, 64, 256});
  DepthLoss(g->PredictDepth(images), depth).backward();
  int checked = 0;
  for (const auto& p : g->named_parameters()) {
    ASSERT_TRUE(p.value().grad().defined()) << p.key();
    EXPECT_GT(p.value().grad().abs().sum().item<double>(), 0.0) << p.key();
    ++checked;
  }
  EXPECT_EQ(checked, 2 * 5 + 2 * 4 + 2 * 2);  // 5 stages, 4 laterals, the 2-conv head
}

// Frozen inside WorldRFT: after training steps on every loss, the geometry encoder's parameters
// are bit for bit those it started with, while the rest moved.
TEST(WorldRft, FrozenGeometryIsBitEqualAfterTrainingSteps) {
  torch::manual_seed(4);
  const WorldRftConfig cfg = LoadConfig("tiny");
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  WorldRft model(cfg, layout);
  model->FreezeGeometry();
  std::vector<torch::Tensor> before, others_before;
  for (const auto& p : model->named_parameters()) {
    (p.key().rfind("geometry.", 0) == 0 ? before : others_before).push_back(p.value().clone());
  }
  torch::optim::AdamW opt(model->parameters(), torch::optim::AdamWOptions(1e-3));
  const PlanInputs in = RandomInputs(layout, 2);
  for (int it = 0; it < 3; ++it) {
    opt.zero_grad();
    Losses(model->forward(in), TargetsFor(model, in, 2), cfg).at("total").backward();
    opt.step();
  }
  size_t g = 0, o = 0;
  double moved = 0.0;
  for (const auto& p : model->named_parameters()) {
    if (p.key().rfind("geometry.", 0) == 0) {
      EXPECT_TRUE(torch::equal(p.value(), before[g++])) << p.key();
    } else {
      moved += (p.value() - others_before[o++]).abs().sum().item<double>();
    }
  }
  EXPECT_GT(g, 0u);
  EXPECT_GT(moved, 0.0);
}

// Local-aware refinement sees local features: a bright box drawn where the plan projects (in front
// of the ego) changes the refinement's step, with everything else equal.
TEST(WorldRft, ObstacleInFrontChangesTheRefinedTrajectory) {
  WorldRft model = TinyInEval(8);
  const CameraLayout& layout = model->layout;
  torch::NoGradGuard no_grad;
  PlanInputs in = RandomInputs(layout, 1);
  in.images.fill_(0.3);
  const PlanOutputs a = model->forward(in);
  // Where a point 12 m ahead on the ground lands in the stitched view.
  const Projection proj = ProjectToCameras(layout, torch::tensor({{{12.0f, 0.0f, 0.0f}}}));
  int cam = -1;
  for (int c = 0; c < proj.valid.size(2); ++c)
    if (proj.valid[0][0][c].item<bool>()) cam = c;
  ASSERT_GE(cam, 0);
  const int u = static_cast<int>(proj.uv[0][0][cam][0].item<float>()) + layout.x0_px[cam];
  const int v = static_cast<int>(proj.uv[0][0][cam][1].item<float>()) + layout.y0_px[cam];
  in.images.index_put_({0, 0, Slice(), Slice(std::max(0, v - 6), v + 2),
                        Slice(std::max(0, u - 6), u + 6)},
                       1.0);
  const PlanOutputs b = model->forward(in);
  const double step_a = (a.traj_iterations.back() - a.traj_iterations[0]).abs().sum().item<double>();
  const double step_b = (b.traj_iterations.back() - b.traj_iterations[0]).abs().sum().item<double>();
  EXPECT_GT(std::abs(step_a - step_b), 1e-5) << step_a << " vs " << step_b;
}

// The two halves compose to the forward, and a plan-only forward (driving, GRPO) gives the same
// plan bit for bit without the heads only imitation's losses read.
TEST(WorldRft, EncoderThenPlannerIsTheForwardAndPlanOnlyChangesNoPlan) {
  WorldRft model = TinyInEval(9);
  const CameraLayout& layout = model->layout;
  torch::NoGradGuard no_grad;
  const PlanInputs in = RandomInputs(layout, 3);
  const PlanOutputs full = model->forward(in);
  const PlanOutputs halves =
      model->PlanFromScene(model->EncodeScene(in.images, true), in.ego_status);
  const PlanOutputs plan_only = model->forward(in, kPlanOnly);
  for (const PlanOutputs* o : {&halves, &plan_only}) {
    EXPECT_TRUE(torch::equal(o->traj, full.traj));
    EXPECT_TRUE(torch::equal(o->traj_log_std, full.traj_log_std));
    EXPECT_TRUE(torch::equal(o->path, full.path));
    EXPECT_TRUE(torch::equal(o->target_mu, full.target_mu));
  }
  EXPECT_TRUE(torch::equal(halves.next_latent, full.next_latent));
  EXPECT_TRUE(torch::equal(halves.semantic_logits, full.semantic_logits));
  EXPECT_FALSE(plan_only.next_latent.defined());
  EXPECT_FALSE(plan_only.semantic_logits.defined());
  // EncoderParameters() is the perception half: every parameter the scene's outputs have a
  // gradient for is in it, and most parameters outside it (the planner's) are not reached.
  torch::AutoGradMode grad_mode(true);
  const std::vector<torch::Tensor> encoder = model->EncoderParameters();
  auto in_encoder = [&](const torch::Tensor& t) {
    return std::any_of(encoder.begin(), encoder.end(),
                       [&](const torch::Tensor& e) { return e.is_same(t); });
  };
  const EncodedScene scene = model->EncodeScene(in.images, true);
  (scene.latent.sum() + scene.local_maps.sum() + scene.semantic_logits.sum()).backward();
  int reached = 0, planner = 0;
  for (const auto& p : model->parameters()) {
    const bool has_grad = p.grad().defined() && p.grad().abs().sum().item<double>() > 0;
    if (has_grad) {
      ++reached;
      EXPECT_TRUE(in_encoder(p)) << "a parameter of shape " << p.sizes()
                                 << " feeds the scene but is not an encoder parameter";
    }
    planner += !in_encoder(p);
  }
  EXPECT_GT(reached, 20);
  EXPECT_GT(planner, 20);
  EXPECT_TRUE(in_encoder(model->position_embedding));
  EXPECT_FALSE(in_encoder(model->task_queries));
}

TEST(WorldRft, AblationSwitchesRun) {
  for (int variant = 0; variant < 4; ++variant) {
    WorldRftConfig cfg = LoadConfig("tiny");
    if (variant == 0) cfg.geometry_encoder = "none";
    if (variant == 1) cfg.use_target = cfg.use_path = false;
    if (variant == 2) cfg.refinement_iterations = 0;
    if (variant == 3) cfg.use_world_model = false, cfg.latent_mode = "all_tokens";
    const CameraLayout layout = NavsimLayout(cfg.rig_scale);
    WorldRft model(cfg, layout);
    const PlanInputs in = RandomInputs(layout, 1);
    const PlanOutputs out = model->forward(in);
    EXPECT_EQ(out.traj.size(1), cfg.traj_points) << variant;
    const auto losses = Losses(out, TargetsFor(model, in, 1), cfg);
    EXPECT_TRUE(std::isfinite(losses.at("total").item<double>())) << variant;
    EXPECT_EQ(out.next_latent.defined(), cfg.use_world_model);
  }
}

}  // namespace
}  // namespace wrft::model

#include "model/worldrft_policy.h"

namespace wrft::model {
namespace {

TEST(WorldRftPolicy, PlansEightPosesFromImagesAndStatus) {
  torch::manual_seed(9);
  const WorldRftConfig cfg = LoadConfig("tiny");
  const CameraLayout layout = NavsimLayout(cfg.rig_scale);
  WorldRft model(cfg, layout);
  const std::string path =
      (std::filesystem::temp_directory_path() / "wrft_policy_test.ckpt").string();
  SaveCheckpoint(path, model);
  auto policy = WorldRftPolicy::Load(path, layout, 1);
  std::vector<uint8_t> image(static_cast<size_t>(layout.view_height_px) * layout.view_width_px * 3,
                             128);
  const WorldRftPlan plan = policy->Plan({image.data()}, {DrivingCommand::kLeft, 6.0, 0.0});
  EXPECT_EQ(plan.traj_ego.size(), 8u);
  EXPECT_EQ(plan.traj_ego.Validate(), "");
  EXPECT_DOUBLE_EQ(plan.traj_ego[7].t_s, 4.0);
  EXPECT_EQ(plan.path_ego.size(), 50u);
  EXPECT_GT(plan.target_b_m.x, 0.0);
  // Deterministic: the same inputs give the same plan.
  const WorldRftPlan again = policy->Plan({image.data()}, {DrivingCommand::kLeft, 6.0, 0.0});
  EXPECT_EQ(again.traj_ego[3].x_m, plan.traj_ego[3].x_m);
  EXPECT_THROW(policy->Plan({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace wrft::model

namespace wrft::model {
namespace {

TEST(Losses, DepthLossMasksSkyAndComparesLogDepth) {
  // 4 x 4 depth: the top half is sky (inf), the bottom half 10 m; prediction 2 x 2 of log(5).
  torch::Tensor depth = torch::full({1, 4, 4}, 10.0);
  depth.index_put_({0, Slice(0, 2)}, std::numeric_limits<double>::infinity());
  const torch::Tensor pred = torch::full({1, 1, 2, 2}, std::log(5.0));
  // Only the bottom row of the prediction is supervised: |log 5 - log 10| = log 2.
  EXPECT_NEAR(DepthLoss(pred, depth).item<double>(), std::log(2.0), 1e-6);
  WorldRft model(LoadConfig("tiny"), NavsimLayout(0.0625));
  const torch::Tensor d = model->geometry->PredictDepth(torch::rand({2, 3, 64, 256}));
  EXPECT_EQ(d.sizes(), (std::vector<int64_t>{2, 1, 16, 64}));
}

}  // namespace
}  // namespace wrft::model
