// lead_head: a checkpoint without it initialises a model with it and plans the same (the head is
// auxiliary), a strict load names the field, the policy reports what the head says in metres and
// m/s, and the lead loss counts gap and speed only where a lead is present (speed only where known).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "model/checkpoint.h"
#include "model/losses.h"
#include "model/networks.h"
#include "model/plan_io.h"
#include "model/worldrft_policy.h"
#include "render/rig.h"

namespace wrft::model {
namespace {

using ::testing::HasSubstr;

TEST(LeadHead, CheckpointWithoutItInitialisesAModelWithItThatPlansTheSame) {
  torch::manual_seed(5);
  const CameraLayout layout = StitchedLayout(render::LoadRig("navsim", 0.0625).rig);
  WorldRft plain(LoadConfig("tiny"), layout);
  plain->eval();
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("wrft_lead_" + std::to_string(getpid()) + ".ckpt"))
                               .string();
  SaveCheckpoint(path, plain);

  WorldRftConfig cfg = LoadConfig("tiny");
  cfg.lead_head = true;
  WorldRft with_lead(cfg, layout);
  try {
    LoadCheckpointInto(path, with_lead);
    ADD_FAILURE() << "a checkpoint without lead_head loaded strictly";
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("lead_head"));
  }
  InitFromCheckpoint(path, with_lead);
  with_lead->eval();

  PlanInputs in;
  in.images = torch::rand({2, 1, 3, layout.view_height_px, layout.view_width_px});
  in.ego_status = torch::zeros({2, 5});
  in.ego_status.index_put_({torch::indexing::Slice(), 1}, 1.0);
  in.ego_status.index_put_({torch::indexing::Slice(), 3}, 8.0);
  torch::NoGradGuard no_grad;
  const PlanOutputs a = plain->forward(in, kPlanOnly);
  const PlanOutputs b = with_lead->forward(in, kPlanOnly);
  EXPECT_FALSE(a.lead.defined());
  ASSERT_TRUE(b.lead.defined());
  EXPECT_EQ(b.lead.sizes(), (std::vector<int64_t>{2, 3}));
  EXPECT_TRUE(torch::equal(a.traj, b.traj));
  // The head's weights change what it says, never the plan.
  for (auto& p : with_lead->lead_head->parameters()) p.normal_(0.0, 0.5);
  const PlanOutputs c = with_lead->forward(in, kPlanOnly);
  EXPECT_TRUE(torch::equal(a.traj, c.traj));
  EXPECT_FALSE(torch::equal(b.lead, c.lead));
  std::filesystem::remove(path);
}

TEST(LeadHead, ThePolicyReportsWhatTheHeadSaysInMetresAndMetresPerSecond) {
  torch::manual_seed(6);
  const CameraLayout layout = StitchedLayout(render::LoadRig("navsim", 0.0625).rig);
  WorldRftConfig cfg = LoadConfig("tiny");
  const size_t bytes = static_cast<size_t>(layout.view_height_px) * layout.view_width_px * 3;
  std::vector<uint8_t> image(bytes);
  for (size_t i = 0; i < bytes; ++i) image[i] = static_cast<uint8_t>((i * 13) % 251);
  const EgoStatusInput ego{DrivingCommand::kStraight, 5.0, 0.0};
  for (const bool lead_head : {false, true}) {
    cfg.lead_head = lead_head;
    WorldRft model(cfg, layout);
    model->eval();
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("wrft_lead_policy_" + std::to_string(getpid()) + ".ckpt"))
                                 .string();
    SaveCheckpoint(path, model);
    auto policy = WorldRftPolicy::Load(path, layout, 1);
    const WorldRftPlan plan = policy->Plan({image.data()}, ego);
    EXPECT_EQ(plan.has_lead, lead_head);
    if (lead_head) {
      // The head's raw outputs on the same input, scaled as the loss reads them.
      torch::NoGradGuard no_grad;
      const PlanOutputs raw = model->forward(MakePlanInputs(layout, {image.data()}, ego), kPlanOnly);
      EXPECT_NEAR(plan.lead.probability, torch::sigmoid(raw.lead[0][0]).item<double>(), 1e-6);
      EXPECT_NEAR(plan.lead.gap_m, raw.lead[0][1].item<double>() * kLeadGapScaleM, 1e-4);
      EXPECT_NEAR(plan.lead.speed_mps, raw.lead[0][2].item<double>() * kLeadSpeedScaleMps, 1e-4);
    }
    std::filesystem::remove(path);
  }
}

TEST(LeadHead, LossCountsGapWhereALeadIsPresentAndSpeedWhereItIsKnown) {
  // Rows: no lead; a lead 20 m ahead at 10 m/s; a lead 40 m ahead whose speed is unknown.
  const torch::Tensor label =
      torch::tensor({0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 20.0f, 10.0f, 1.0f, 1.0f, 40.0f, 0.0f, 0.0f})
          .view({3, 4});
  // Presence logits far on the right side, gaps and speeds exact where they count.
  const float gap_scale = static_cast<float>(kLeadGapScaleM);
  torch::Tensor out = torch::tensor({-30.0f, 7.0f, 9.0f,                 //
                                     30.0f, 20.0f / gap_scale, 1.0f,      //
                                     30.0f, 40.0f / gap_scale, 5.0f})
                          .view({3, 3});
  EXPECT_NEAR(LeadLoss(out, label).item<double>(), 0.0, 1e-6);
  // A gap 2 m off on the present lead with a known speed: the mean over the two present rows.
  out[1][1] = (20.0f + 2.0f) / gap_scale;
  EXPECT_NEAR(LeadLoss(out, label).item<double>(), 2.0 / kLeadGapScaleM / 2.0, 1e-6);
  // A speed 5 m/s off counts over the one row whose speed is known.
  out[1][1] = 20.0f / gap_scale;
  out[1][2] = 1.5f;
  EXPECT_NEAR(LeadLoss(out, label).item<double>(), 5.0 / kLeadSpeedScaleMps, 1e-6);
  // A wrong presence costs its cross-entropy.
  out[1][2] = 1.0f;
  out[0][0] = 0.0f;
  EXPECT_NEAR(LeadLoss(out, label).item<double>(), std::log(2.0) / 3.0, 1e-6);
}

}  // namespace
}  // namespace wrft::model
