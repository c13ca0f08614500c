// previous_frame_input: a checkpoint without it widens into a model with it and plans the same
// until the new stem weights move; then the previous frame reaches the plan, and the driving
// policy forgets it at BeginEpisode().
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "model/checkpoint.h"
#include "model/networks.h"
#include "model/worldrft_policy.h"
#include "render/rig.h"

namespace wrft::model {
namespace {

using ::testing::HasSubstr;

CameraLayout TinyLayout() { return StitchedLayout(render::LoadRig("navsim", 0.0625).rig); }

WorldRftConfig WithPreviousFrame() {
  WorldRftConfig cfg = LoadConfig("tiny");
  cfg.previous_frame_input = true;
  return cfg;
}

std::string TempCheckpoint(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("wrft_prev_" + std::to_string(getpid()) + "_" + name + ".ckpt"))
      .string();
}

torch::Tensor StemWeight(WorldRft& m) { return m->backbone->stem->ptr(0)->parameters()[0]; }

TEST(PreviousFrame, WidenedCheckpointPlansAsTheOriginalUntilItsNewWeightsMove) {
  torch::manual_seed(3);
  const CameraLayout layout = TinyLayout();
  WorldRft single(LoadConfig("tiny"), layout);
  single->eval();
  const std::string path = TempCheckpoint("single");
  SaveCheckpoint(path, single);

  WorldRft widened(WithPreviousFrame(), layout);
  // A strict load names the field; the training init widens.
  try {
    LoadCheckpointInto(path, widened);
    ADD_FAILURE() << "a checkpoint without previous_frame_input loaded strictly";
  } catch (const CheckpointError& e) {
    EXPECT_THAT(e.what(), HasSubstr("previous_frame_input"));
  }
  InitFromCheckpoint(path, widened);
  widened->eval();
  EXPECT_EQ(StemWeight(widened).size(1), 6);
  EXPECT_TRUE(StemWeight(widened).narrow(1, 3, 3).eq(0).all().item<bool>());

  PlanInputs in;
  in.images = torch::rand({2, 1, 3, layout.view_height_px, layout.view_width_px});
  in.ego_status = torch::zeros({2, 5});
  in.ego_status.index_put_({torch::indexing::Slice(), 1}, 1.0);
  in.ego_status.index_put_({torch::indexing::Slice(), 3}, 6.0);
  const torch::Tensor previous = torch::rand_like(in.images);
  torch::NoGradGuard no_grad;
  const torch::Tensor expected = single->forward(in, kPlanOnly).traj;
  PlanInputs stacked = in;
  stacked.images = ModelImages(widened->config, in.images, previous);
  EXPECT_EQ(stacked.images.size(2), 6);
  EXPECT_TRUE(torch::allclose(widened->forward(stacked, kPlanOnly).traj, expected, 1e-4, 1e-5));

  // Once the difference channels carry weight, the previous frame changes the plan; with no
  // previous frame (an episode's first tick) the difference is zero and the plan is the original.
  StemWeight(widened).narrow(1, 3, 3).normal_(0.0, 0.2);
  const torch::Tensor moved = widened->forward(stacked, kPlanOnly).traj;
  EXPECT_GT((moved - expected).abs().max().item<double>(), 1e-3);
  PlanInputs first = in;
  first.images = ModelImages(widened->config, in.images, torch::Tensor());
  EXPECT_TRUE(torch::allclose(widened->forward(first, kPlanOnly).traj, expected, 1e-4, 1e-5));

  // Three channels into the widened model is a clear error, not a convolution shape message.
  try {
    widened->forward(in, kPlanOnly);
    ADD_FAILURE() << "3-channel images ran through a 6-channel model";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("ModelImages"));
  }
  std::filesystem::remove(path);
}

TEST(PreviousFrame, PolicyReadsTheLastPlansViewsAndForgetsThemAtBeginEpisode) {
  torch::manual_seed(4);
  const CameraLayout layout = TinyLayout();
  WorldRft model(WithPreviousFrame(), layout);
  {
    torch::NoGradGuard no_grad;
    StemWeight(model).narrow(1, 3, 3).normal_(0.0, 0.2);
  }
  const std::string path = TempCheckpoint("policy");
  SaveCheckpoint(path, model);
  auto policy = WorldRftPolicy::Load(path, layout, 1);
  const size_t bytes = static_cast<size_t>(layout.view_height_px) * layout.view_width_px * 3;
  std::vector<uint8_t> a(bytes), b(bytes);
  for (size_t i = 0; i < bytes; ++i) {
    a[i] = static_cast<uint8_t>((i * 13) % 251);
    b[i] = static_cast<uint8_t>((i * 7 + 90) % 253);
  }
  const EgoStatusInput ego{DrivingCommand::kStraight, 5.0, 0.0};
  policy->BeginEpisode();
  policy->Plan({a.data()}, ego);
  const double after_a = policy->Plan({b.data()}, ego).traj_ego[7].x_m;
  policy->BeginEpisode();
  const double first = policy->Plan({b.data()}, ego).traj_ego[7].x_m;
  EXPECT_NE(after_a, first);
  policy->BeginEpisode();
  policy->Plan({a.data()}, ego);
  EXPECT_EQ(policy->Plan({b.data()}, ego).traj_ego[7].x_m, after_a);  // same history, same plan
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wrft::model
