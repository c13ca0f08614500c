// harness/train: the dataset round trip, the spatial-path ground truth, the collision reward and a
// GRPO step by hand, and collect -> train-geometry -> train (with resume) -> rft end to end on
// the smoke suite, one thread.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "harness/eval/episode.h"
#include "harness/eval/rig_layout.h"
#include "harness/train/average.h"
#include "harness/train/collect.h"
#include "harness/train/collision_reward.h"
#include "harness/train/dataset.h"
#include "harness/train/executed_samples.h"
#include "harness/train/imitation.h"
#include "harness/train/lead_label.h"
#include "harness/train/offroad_reward.h"
#include "harness/train/progress_reward.h"
#include "harness/train/reverse_reward.h"
#include "harness/train/rft.h"
#include "harness/train/rft_settings.h"
#include "harness/train/state_pick.h"
#include "harness/train/tensor_dataset.h"
#include "model/checkpoint.h"
#include "model/grpo.h"
#include "model/losses.h"
#include "model/networks.h"
#include "render/rig.h"
#include "scenarios/scenario_loader.h"

namespace wrft::train {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("wrft_train_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

Sample MakeSample(const DatasetShape& sh, int k) {
  Sample s;
  s.scenario_index = 3;
  s.step = 5 * k;
  s.time_s = 0.5f * k;
  s.next = -1;
  s.command = static_cast<uint8_t>(k % 3);
  s.speed_mps = 7.5f + k;
  s.accel_mps2 = -0.5f;
  for (int i = 0; i < 3 * sh.traj_points; ++i) s.plan.push_back(0.25f * i + k);
  for (int i = 0; i < 2 * sh.path_points; ++i) s.path.push_back(1.5f * i);
  s.path_mask.assign(sh.path_points, 1);
  s.path_mask.back() = 0;
  const size_t px = static_cast<size_t>(sh.views) * sh.height_px * sh.width_px;
  for (size_t i = 0; i < 3 * px; ++i) s.rgb.push_back(static_cast<uint8_t>((i * 7 + k) % 251));
  const size_t q = static_cast<size_t>(sh.views) * sh.QuarterHeight() * sh.QuarterWidth();
  for (size_t i = 0; i < q; ++i) {
    s.semantic_q.push_back(static_cast<uint8_t>(i % 12));
    s.log_depth_q.push_back(i % 5 == 0 ? std::nanf("") : 0.01f * i);
  }
  AgentFuture a;
  a.cls = 1;
  a.length_m = 4.5f;
  a.width_m = 1.9f;
  a.present.assign(kFutureSteps, 1);
  a.present[40] = 0;
  for (int j = 0; j < kFutureSteps; ++j) a.pose.insert(a.pose.end(), {10.0f + j, 0.5f, 0.01f * j});
  s.agents.push_back(a);
  return s;
}

// previous_frame_input's inputs: the previous tick is the inverse of `next`, within an episode,
// and the difference channels are zero at an episode's first tick.
TEST(Dataset, PreviousTickIsTheInverseOfNextAndItsDifferenceIsZeroAtAnEpisodeStart) {
  TensorDataset d;
  // Two episodes: samples 0 -> 1 -> 2 and 3 -> 4.
  d.scenario = {0, 0, 0, 1, 1};
  d.next = torch::tensor({1, 2, -1, 4, -1}, torch::kLong);
  d.rgb = torch::randint(0, 256, {5, 1, 2, 4, 3}, torch::kUInt8);
  d.ego_status = torch::zeros({5, 5});
  const torch::Tensor ids = torch::tensor({0, 1, 2, 3, 4}, torch::kLong);
  EXPECT_TRUE(PreviousIds(d, ids).equal(torch::tensor({0, 0, 1, 3, 3}, torch::kLong)));
  EXPECT_TRUE(PreviousIds(d, NextIds(d, ids)).equal(torch::tensor({0, 1, 1, 3, 3}, torch::kLong)));
  const torch::Tensor plain = BatchInputs(d, ids).images;
  const torch::Tensor stacked = BatchInputs(d, ids, /*previous_frame=*/true).images;
  ASSERT_EQ(stacked.sizes(), (std::vector<int64_t>{5, 1, 6, 2, 4}));
  EXPECT_TRUE(stacked.narrow(2, 0, 3).equal(plain));
  const torch::Tensor diff = stacked.narrow(2, 3, 3);
  for (int64_t i : {0, 3}) EXPECT_TRUE(diff[i].eq(0).all().item<bool>()) << i;
  for (int64_t i : {1, 2, 4}) {
    EXPECT_TRUE(torch::allclose(diff[i], plain[i] - plain[i - 1])) << i;
    EXPECT_GT(diff[i].abs().max().item<double>(), 0.0) << i;
  }
}

TEST(Dataset, ShardRoundTripIsExactAndCorruptionIsNamed) {
  const fs::path dir = TempDir("roundtrip");
  DatasetShape sh;
  sh.height_px = 8;
  sh.width_px = 16;
  std::vector<Sample> in = {MakeSample(sh, 0), MakeSample(sh, 1)};
  in[0].next = 1;
  const std::string path = (dir / "ep_00000.bin").string();
  const uint64_t checksum = WriteShard(path, sh, in);
  uint64_t read_checksum = 0;
  const std::vector<Sample> out = ReadShard(path, sh, &read_checksum);
  EXPECT_EQ(read_checksum, checksum);
  ASSERT_EQ(out.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(out[k].next, in[k].next);
    EXPECT_EQ(out[k].command, in[k].command);
    EXPECT_EQ(out[k].speed_mps, in[k].speed_mps);
    EXPECT_EQ(out[k].plan, in[k].plan);
    EXPECT_EQ(out[k].path, in[k].path);
    EXPECT_EQ(out[k].path_mask, in[k].path_mask);
    EXPECT_EQ(out[k].rgb, in[k].rgb);
    EXPECT_EQ(out[k].semantic_q, in[k].semantic_q);
    for (size_t i = 0; i < in[k].log_depth_q.size(); ++i) {
      const float a = in[k].log_depth_q[i], b = out[k].log_depth_q[i];
      EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << i;
    }
    ASSERT_EQ(out[k].agents.size(), 1u);
    EXPECT_EQ(out[k].agents[0].pose, in[k].agents[0].pose);
    EXPECT_EQ(out[k].agents[0].present, in[k].agents[0].present);
  }
  // One flipped byte: the checksum names the file.
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x7f');
  }
  try {
    ReadShard(path, sh);
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_THAT(e.what(), HasSubstr("ep_00000.bin: checksum mismatch"));
  }
  std::ofstream(dir / "empty.bin").close();
  EXPECT_THROW(ReadShard((dir / "empty.bin").string(), sh), DatasetError);
  DatasetShape other = sh;
  other.width_px = 32;
  Sample bad = MakeSample(sh, 0);
  EXPECT_THROW(WriteShard((dir / "bad.bin").string(), other, {bad}), DatasetError);
  try {
    ReadIndex(dir.string());
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no dataset index"));
  }
}

TEST(Collect, SpatialPathFollowsTheDriveThenTheRoute) {
  // The ego at (100, 50) heading north (+y); it drives 10 m north, then the route turns east.
  const Pose2 X_WE{100.0, 50.0, M_PI / 2};
  std::vector<Point2> future;
  for (int k = 0; k <= 100; ++k) future.push_back({100.0, 50.0 + 0.1 * k});
  const std::vector<Point2> route = {{100.0, 0.0}, {100.0, 60.0}, {130.0, 60.0}};
  std::vector<float> path;
  std::vector<uint8_t> mask;
  SpatialPathTarget(X_WE, future, route, 25, 2.0, &path, &mask);
  // Ego frame: x forward (north), y left (west). 2 m, 4 m, ... along the drive.
  EXPECT_NEAR(path[0], 2.0, 1e-4);
  EXPECT_NEAR(path[1], 0.0, 1e-4);
  EXPECT_NEAR(path[2 * 4], 10.0, 1e-4);  // 10 m: the end of the drive
  // 14 m along: 4 m past the turn's corner at 10 m ahead, i.e. 4 m to the right (y = -4).
  EXPECT_NEAR(path[2 * 6], 10.0, 1e-4);
  EXPECT_NEAR(path[2 * 6 + 1], -4.0, 1e-4);
  // The route ends 30 m past the corner: 40 m in all, so 20 points exist and 5 are masked.
  for (int i = 0; i < 25; ++i) EXPECT_EQ(mask[i], i < 20 ? 1 : 0) << i;
}

// A car standing or driving at `speed_mps` along x from (x, y) in the ego frame, recorded for
// `steps` steps.
AgentFuture CarAt(float x, float y, float speed_mps, int steps = kFutureSteps) {
  AgentFuture a;
  a.length_m = 4.0f;
  a.width_m = 2.0f;
  a.present.assign(kFutureSteps, 0);
  for (int j = 0; j < kFutureSteps; ++j) {
    a.present[j] = j < steps ? 1 : 0;
    a.pose.insert(a.pose.end(), {x + 0.1f * j * speed_mps, y, 0.0f});
  }
  return a;
}

TEST(LeadLabel, NearestAgentInThePathAlongItsCurveWithGapAndSpeed) {
  Sample s;
  // A path straight ahead for 20 m, a left quarter circle of radius 20 m, then straight along y.
  const double bend_end = 20.0 + 10.0 * M_PI;
  for (int i = 1; i <= 50; ++i) {
    const double arc = 2.0 * i;
    double x = arc, y = 0.0;
    if (arc > bend_end) {
      x = 40.0;
      y = 20.0 + (arc - bend_end);
    } else if (arc > 20.0) {
      const double phi = (arc - 20.0) / 20.0;
      x = 20.0 + 20.0 * std::sin(phi);
      y = 20.0 - 20.0 * std::cos(phi);
    }
    s.path.insert(s.path.end(), {static_cast<float>(x), static_cast<float>(y)});
  }
  s.path_mask.assign(50, 1);
  EXPECT_FALSE(LeadOf(s).present);  // nobody there

  s.agents = {CarAt(-6.0f, 0.0f, 0.0f),   // behind the ego
              CarAt(12.0f, 3.5f, 0.0f),   // in the next lane
              CarAt(45.0f, 0.0f, 0.0f),   // straight ahead, but the path has turned left
              CarAt(38.0f, 13.0f, 5.0f)}; // on the bend, driving 5 m/s
  LeadLabel lead = LeadOf(s);
  ASSERT_TRUE(lead.present);
  // (38, 13) lies 0.7 m inside the arc at phi = atan2(18, 7): 20 + 20 phi m along, less half its
  // length (the 2 m chords shorten the arc by under 0.1 m).
  EXPECT_NEAR(lead.gap_m, 20.0 + 20.0 * std::atan2(18.0, 7.0) - 2.0, 0.3);
  EXPECT_NEAR(lead.speed_mps, 5.0, 1e-4);
  EXPECT_TRUE(lead.speed_known);

  // A nearer car standing in the path wins; its speed is 0 and known.
  s.agents.push_back(CarAt(15.0f, -0.8f, 0.0f));
  lead = LeadOf(s);
  ASSERT_TRUE(lead.present);
  EXPECT_NEAR(lead.gap_m, 13.0, 1e-4);
  EXPECT_EQ(lead.speed_mps, 0.0f);
  EXPECT_TRUE(lead.speed_known);

  // Recorded at the tick alone, its speed is unknown; recorded 3 steps, measured over those.
  s.agents.back() = CarAt(15.0f, -0.8f, 8.0f, 1);
  EXPECT_FALSE(LeadOf(s).speed_known);
  s.agents.back() = CarAt(15.0f, -0.8f, 8.0f, 3);
  EXPECT_NEAR(LeadOf(s).speed_mps, 8.0, 1e-4);

  // At the ego's origin (not ahead), 62 m along the path (beyond 60 m), or with no path at all,
  // there is no lead.
  s.agents = {CarAt(0.0f, 0.0f, 0.0f)};
  EXPECT_FALSE(LeadOf(s).present);
  s.agents = {CarAt(40.0f, static_cast<float>(20.0 + 64.0 - bend_end), 0.0f)};
  EXPECT_FALSE(LeadOf(s).present);
  s.agents = {CarAt(40.0f, static_cast<float>(20.0 + 60.0 - bend_end), 0.0f)};
  EXPECT_TRUE(LeadOf(s).present);  // 58 m: still a lead
  s.agents = {CarAt(38.0f, 13.0f, 5.0f)};
  s.path_mask.assign(50, 0);
  EXPECT_FALSE(LeadOf(s).present);
}

TEST(CollisionReward, DrivingIntoAStoppedCarIsMinusOneFromFirstContactStoppingShortIsZero) {
  const AgentFuture car = CarAt(20.0f, 0.0f, 0.0f);
  // Sample 0 drives 4 m per 0.5 s straight into it; sample 1 stops 10 m short of its rear.
  const int T = 8;
  std::vector<float> xy;
  for (int j = 0; j < T; ++j) xy.insert(xy.end(), {4.0f * (j + 1), 0.0f});
  for (int j = 0; j < T; ++j) xy.insert(xy.end(), {std::min(2.0f * (j + 1), 8.0f - 4.1f), 0.0f});
  const std::vector<float> r = CollisionRewards(xy.data(), 2, T, 0.5, {car});
  // The ego's front bumper (4.049 m ahead of the rear axle) reaches the car's rear (18 m) when the
  // rear axle passes 13.95 m: point 3 (16 m) and every later one.
  for (int j = 0; j < T; ++j) EXPECT_EQ(r[j], j >= 3 ? -1.0f : 0.0f) << j;
  for (int j = 0; j < T; ++j) EXPECT_EQ(r[T + j], 0.0f) << j;
}

TEST(CollisionReward, ABackingUpSampleKeepsFacingAheadSoWhatStandsInFrontOfItStillCounts) {
  // Something 1 m square stands 2.5 m ahead of the rear axle, inside the ego's box (its front
  // bumper is 4.049 m ahead of the axle). A sample that backs up 0.2 m per point keeps facing +x,
  // so its box still covers the thing from the first point on. Before, the backing steps turned
  // its heading round and its box lay behind the axle: no overlap at all.
  AgentFuture thing = CarAt(2.5f, 0.0f, 0.0f);
  thing.length_m = 1.0f;
  thing.width_m = 1.0f;
  const int T = 8;
  std::vector<float> back;
  for (int j = 0; j < T; ++j) back.insert(back.end(), {-0.2f * (j + 1), 0.0f});
  const std::vector<double> yaws = PointHeadings(back.data(), T);
  for (int j = 0; j < T; ++j) EXPECT_EQ(yaws[j], 0.0) << j;
  const std::vector<float> r = CollisionRewards(back.data(), 1, T, 0.5, {thing});
  for (int j = 0; j < T; ++j) EXPECT_EQ(r[j], -1.0f) << j;
  // A sample that drives ahead and turns left keeps the heading of its steps.
  std::vector<float> turn = {1.0f, 0.0f, 2.0f, 0.5f, 2.5f, 1.5f, 2.6f, 3.0f};
  const std::vector<double> turn_yaws = PointHeadings(turn.data(), 4);
  // (The points are floats: 2.6f is 2.5999999 m.)
  EXPECT_NEAR(turn_yaws[0], 0.0, 1e-6);
  EXPECT_NEAR(turn_yaws[1], std::atan2(0.5, 1.0), 1e-6);
  EXPECT_NEAR(turn_yaws[2], std::atan2(1.0, 0.5), 1e-6);
  EXPECT_NEAR(turn_yaws[3], std::atan2(1.5, 0.1), 1e-6);
}

TEST(OffRoadReward, DriftingOffARoadIsMinusOneFromTheFirstCornerOutsideStayingOnItIsZero) {
  // A 4 m wide road along world +y (x in [98, 102]); the ego at (100, 50) heading +y, so its
  // frame's +x is the world's +y and its +y (left) the world's -x.
  const scoring::PolygonLayer road({{{98, 40}, {102, 40}, {102, 120}, {98, 120}}}, {0});
  const Pose2 X_W_ego{100.0, 50.0, M_PI / 2.0};
  const int T = 8;
  std::vector<float> xy;
  // Sample 0 drives 5 m per point down the road's middle; sample 1 drifts 0.2 m left per point.
  for (int j = 0; j < T; ++j) xy.insert(xy.end(), {5.0f * (j + 1), 0.0f});
  for (int j = 0; j < T; ++j) xy.insert(xy.end(), {5.0f * (j + 1), 0.2f * (j + 1)});
  const std::vector<float> r = OffRoadRewards(xy.data(), 2, T, X_W_ego, road);
  // Sample 1's front-left corner lies 1.148 m left of the axle line and, at its heading of
  // atan(0.2 / 5), 0.16 m further left: 1.31 m beyond its lateral offset, which passes the road's
  // edge (2 m) from point 3 (0.8 m) on; point 2 (0.6 m) still has 0.09 m to spare.
  for (int j = 0; j < T; ++j) EXPECT_EQ(r[j], 0.0f) << j;
  for (int j = 0; j < T; ++j) EXPECT_EQ(r[T + j], j >= 3 ? -1.0f : 0.0f) << j;
  // Off the road's end: the same straight sample planned from 30 m further on leaves it at 120 m.
  const std::vector<float> end = OffRoadRewards(xy.data(), 1, T, {100.0, 80.0, M_PI / 2.0}, road);
  // The front bumper (4.049 m ahead of the axle) passes y = 120 when the axle passes 35.95 m
  // along: point 7 (40 m) and no earlier one.
  for (int j = 0; j < T; ++j) EXPECT_EQ(end[j], j >= 7 ? -1.0f : 0.0f) << j;
}

TEST(ReverseReward, BackingUpIsMinusOneFromTheFirstPointBehindTheStartDrivingOnIsZero) {
  const int T = 8;
  std::vector<float> xy;
  // Sample 0 drives on at 1 m per point; sample 1 stands, then backs up 0.1 m per point from
  // point 3 on (-0.1, -0.2, -0.3, ...); sample 2 stops and creeps back 0.2 m in all, within the
  // tolerance; sample 3 turns more than 90 degrees but stays ahead of its start line.
  for (int j = 0; j < T; ++j) xy.insert(xy.end(), {1.0f * (j + 1), 0.0f});
  for (int j = 0; j < T; ++j) xy.insert(xy.end(), {j < 3 ? 0.0f : -0.1f * (j - 2), 0.05f});
  for (int j = 0; j < T; ++j) xy.insert(xy.end(), {j < 4 ? 0.0f : -0.2f, 0.0f});
  for (int j = 0; j < T; ++j) {
    const float a = 0.3f * (j + 1);  // up to 2.4 rad on a 6 m radius
    xy.insert(xy.end(), {6.0f * std::sin(a), 6.0f * (1.0f - std::cos(a))});
  }
  const std::vector<float> r = ReverseRewards(xy.data(), 4, T);
  for (int j = 0; j < T; ++j) EXPECT_EQ(r[j], 0.0f) << j;
  // Sample 1 passes 0.25 m behind its start at point 5 (-0.3 m).
  for (int j = 0; j < T; ++j) EXPECT_EQ(r[T + j], j >= 5 ? -1.0f : 0.0f) << j;
  for (int j = 0; j < T; ++j) EXPECT_EQ(r[2 * T + j], 0.0f) << j;
  for (int j = 0; j < T; ++j) EXPECT_EQ(r[3 * T + j], 0.0f) << j;
  // With no tolerance samples 1 and 2 fail from their first point behind the start.
  const std::vector<float> strict = ReverseRewards(xy.data(), 4, T, 0.0);
  for (int j = 0; j < T; ++j) EXPECT_EQ(strict[T + j], j >= 3 ? -1.0f : 0.0f) << j;
  for (int j = 0; j < T; ++j) EXPECT_EQ(strict[2 * T + j], j >= 4 ? -1.0f : 0.0f) << j;
  EXPECT_THROW(ReverseRewards(xy.data(), 4, T, std::nan("")), std::invalid_argument);
}

TEST(CombineByMinimum, APointCostsTheLargestWeightAmongTheTermsThatFailThere) {
  // Three points: none fails, only the weighted term fails, both fail.
  std::vector<float> rewards = {0.0f, 0.0f, -1.0f};
  CombineByMinimum(rewards, {0.0f, -1.0f, -1.0f}, 0.5);
  EXPECT_EQ(rewards, (std::vector<float>{0.0f, -0.5f, -1.0f}));
  // A weight above 1 makes the term the larger cost where both fail.
  CombineByMinimum(rewards, {0.0f, 0.0f, -1.0f}, 2.0);
  EXPECT_EQ(rewards, (std::vector<float>{0.0f, -0.5f, -2.0f}));
  EXPECT_THROW(CombineByMinimum(rewards, {0.0f}, 1.0), std::invalid_argument);
}

TEST(ProgressReward, EpOfEachSampleAgainstTheBestThatDidNotFailOnTheLastPointOnly) {
  // The mean plan bends: 5 m per point along +x for 4 points, then 5 m per point along +y (arc
  // 20 m at point 3, 40 m at point 7).
  const int T = 8;
  std::vector<float> mean;
  for (int j = 0; j < 4; ++j) mean.insert(mean.end(), {5.0f * (j + 1), 0.0f});
  for (int j = 0; j < 4; ++j) mean.insert(mean.end(), {20.0f, 5.0f * (j + 1)});
  // Four samples, only their last points matter: at arc 30 m (on the bend's second leg, 0.5 m
  // to its side), at 40 m (the mean's end), 10 m past it (on the straight extension) and at 60 m
  // but failing (a collision from point 5 on).
  std::vector<float> xy(4 * T * 2, 0.0f);
  auto set_last = [&](int g, float x, float y) {
    xy[(g * T + T - 1) * 2] = x;
    xy[(g * T + T - 1) * 2 + 1] = y;
  };
  set_last(0, 20.5f, 10.0f);
  set_last(1, 20.0f, 20.0f);
  set_last(2, 20.0f, 30.0f);
  set_last(3, 20.0f, 40.0f);
  std::vector<float> rewards(4 * T, 0.0f);
  for (int j = 5; j < T; ++j) rewards[3 * T + j] = -1.0f;
  AddProgressRewards(xy.data(), mean.data(), 4, T, 0.5, rewards.data());
  // The best sample that did not fail is sample 2 (50 m): EP 0.6, 0.8, 1; the failed one 0.
  EXPECT_NEAR(rewards[T - 1], 0.5 * 30.0 / 50.0, 1e-5);
  EXPECT_NEAR(rewards[2 * T - 1], 0.5 * 40.0 / 50.0, 1e-5);
  EXPECT_NEAR(rewards[3 * T - 1], 0.5, 1e-5);
  EXPECT_EQ(rewards[4 * T - 1], -1.0f);
  for (int g = 0; g < 4; ++g) {
    for (int j = 0; j < T - 1; ++j) EXPECT_EQ(rewards[g * T + j], g == 3 && j >= 5 ? -1.0f : 0.0f);
  }
  // Under NAVSIM's 5 m threshold nothing is compared: EP 1 for every sample that did not fail.
  std::vector<float> creep(2 * T * 2, 0.0f), creep_mean(T * 2, 0.0f);
  for (int j = 0; j < T; ++j) creep_mean[2 * j] = 0.5f * (j + 1);
  creep[(T - 1) * 2] = 1.0f;
  creep[(2 * T - 1) * 2] = 4.0f;
  std::vector<float> small(2 * T, 0.0f);
  AddProgressRewards(creep.data(), creep_mean.data(), 2, T, 0.5, small.data());
  EXPECT_NEAR(small[T - 1], 0.5, 1e-6);
  EXPECT_NEAR(small[2 * T - 1], 0.5, 1e-6);
  // A mean plan that stands has no path: EP 1 as well (no progress to compare).
  std::vector<float> stand(T * 2, 0.0f), none(2 * T, 0.0f);
  AddProgressRewards(creep.data(), stand.data(), 2, T, 0.5, none.data());
  EXPECT_NEAR(none[T - 1], 0.5, 1e-6);
}

TEST(TimeToCollisionReward, ClosingOnAStoppedCarFailsBeforeContactStoppingShortDoesNot) {
  const int T = 8;
  // A car stopped with its centre 30 m ahead (4 m long: its rear at 28 m).
  const AgentFuture parked = CarAt(30.0f, 0.0f, 0.0f);
  std::vector<float> xy;
  // Sample 0 keeps 10 m/s (5 m per 0.5 s): its bumper (4.049 m ahead of the rear axle) reaches
  // 28 m at point 4 (25 m); moved ahead by 0.9 s x 10 m/s it does from 14.95 m, point 2 (15 m).
  for (int j = 0; j < T; ++j) xy.insert(xy.end(), {5.0f * (j + 1), 0.0f});
  // Sample 1 brakes to a stop at 12 m: at point 3 (11 m, 4 m/s) its bumper moved ahead by
  // 3.6 m is at 18.6 m, far short of the car.
  for (float x : {3.0f, 6.0f, 9.0f, 11.0f, 12.0f, 12.0f, 12.0f, 12.0f}) xy.insert(xy.end(), {x, 0.0f});
  const std::vector<float> ttc = TimeToCollisionRewards(xy.data(), 2, T, 0.5, {parked});
  const std::vector<float> hit = CollisionRewards(xy.data(), 2, T, 0.5, {parked});
  for (int j = 0; j < T; ++j) {
    EXPECT_EQ(ttc[j], j >= 2 ? -1.0f : 0.0f) << j;
    EXPECT_EQ(hit[j], j >= 4 ? -1.0f : 0.0f) << j;
    EXPECT_EQ(ttc[T + j], 0.0f) << j;
    EXPECT_EQ(hit[T + j], 0.0f) << j;
  }
  // A standing ego is never a TTC violation (below the scorer's 0.005 m/s), even touching it.
  const std::vector<float> standing(2 * T, 0.0f);
  AgentFuture touching = parked;
  for (int j = 0; j < kFutureSteps; ++j) touching.pose[3 * j] = 5.0f;
  for (float r : TimeToCollisionRewards(standing.data(), 1, T, 0.5, {touching})) EXPECT_EQ(r, 0.0f);
}

TEST(CollisionReward, AtFaultRuleIgnoresCarsFromBehindAndContactsWhileStandingNotStoppedCars) {
  const int T = 8;
  // A car 6 m behind the rear axle doing 8 m/s catches up with an ego creeping at 1 m/s.
  AgentFuture follower;
  follower.length_m = 4.0f;
  follower.width_m = 2.0f;
  follower.present.assign(kFutureSteps, 1);
  for (int j = 0; j < kFutureSteps; ++j)
    follower.pose.insert(follower.pose.end(), {-6.0f + 0.8f * j, 0.0f, 0.0f});
  std::vector<float> creep;
  for (int j = 0; j < T; ++j) creep.insert(creep.end(), {0.5f * (j + 1), 0.0f});
  const std::vector<float> any = CollisionRewards(creep.data(), 1, T, 0.5, {follower});
  const std::vector<float> fault =
      CollisionRewards(creep.data(), 1, T, 0.5, {follower}, {}, CollisionRule::kAtFault);
  EXPECT_EQ(any[T - 1], -1.0f);  // the overlap happens ...
  for (int j = 0; j < T; ++j) EXPECT_EQ(fault[j], 0.0f) << j;  // ... and is not the ego's fault

  // A standing ego (every point at the origin) touched by a car crossing in front of it.
  AgentFuture crossing;
  crossing.length_m = 4.0f;
  crossing.width_m = 2.0f;
  crossing.present.assign(kFutureSteps, 1);
  for (int j = 0; j < kFutureSteps; ++j)
    crossing.pose.insert(crossing.pose.end(), {2.0f, -10.0f + 0.5f * j, 1.5708f});
  const std::vector<float> standing(2 * T, 0.0f);
  EXPECT_EQ(CollisionRewards(standing.data(), 1, T, 0.5, {crossing})[T - 1], -1.0f);
  EXPECT_EQ(CollisionRewards(standing.data(), 1, T, 0.5, {crossing}, {}, CollisionRule::kAtFault)
                [T - 1],
            0.0f);

  // Driving into a stopped car ahead stays the ego's fault, from the same first contact.
  const AgentFuture parked = CarAt(20.0f, 0.0f, 0.0f);
  std::vector<float> into;
  for (int j = 0; j < T; ++j) into.insert(into.end(), {4.0f * (j + 1), 0.0f});
  EXPECT_EQ(CollisionRewards(into.data(), 1, T, 0.5, {parked}),
            CollisionRewards(into.data(), 1, T, 0.5, {parked}, {}, CollisionRule::kAtFault));
  EXPECT_EQ(CollisionRewards(into.data(), 1, T, 0.5, {parked}, {}, CollisionRule::kAtFault)[3],
            -1.0f);
}

// --informative-states: a group has an advantage where two samples score differently at a point;
// the informative states are kept first, evenly spaced, then the rest; short lists repeat.
TEST(ExecutedSamples, APlanBlendMovesEachSampleHalfwayAcrossThePreviousPath) {
  // The plan executed 0.5 s ago, 5 m back, went straight on the ego's line at 10 m/s; two samples
  // now run 1 m and 2 m to its left. Blended by 0.5 they lie 0.5 m and 1 m left, as far along as
  // before; by 0 or without a previous plan (an episode's first tick) they stay where they are.
  const int G = 2, T = 8;
  std::vector<float> xy;
  for (int g = 0; g < G; ++g) {
    for (int j = 0; j < T; ++j) {
      xy.push_back(5.0f * (j + 1));
      xy.push_back(1.0f + g);
    }
  }
  std::vector<TrajectoryPoint> straight;
  for (int j = 1; j <= T; ++j) straight.push_back({0.5 * j, 5.0 * j, 0.0, 0.0});
  const harness::PreviousPlan previous{Trajectory(straight), {0.0, 0.0, 0.0}, {5.0, 0.0, 0.0}, 0.5};
  const std::vector<float> blended = SamplesAsExecuted(xy.data(), G, T, 0.5, previous, 0.5);
  ASSERT_EQ(blended.size(), xy.size());
  for (int g = 0; g < G; ++g) {
    for (int j = 0; j < T; ++j) {
      EXPECT_NEAR(blended[(g * T + j) * 2], 5.0f * (j + 1), 1e-5) << g << " " << j;
      EXPECT_NEAR(blended[(g * T + j) * 2 + 1], 0.5 * (1.0 + g), 1e-5) << g << " " << j;
    }
  }
  EXPECT_EQ(SamplesAsExecuted(xy.data(), G, T, 0.5, previous, 0.0), xy);
  EXPECT_EQ(SamplesAsExecuted(xy.data(), G, T, 0.5, harness::PreviousPlan{}, 0.5), xy);
}

TEST(StatePick, InformativeStatesComeFirstEvenlySpaced) {
  const std::vector<float> same{-1, -1, 0, -1, -1, 0};       // G = 2, T = 3: equal rows
  const std::vector<float> differ{-1, -1, -1, 0, -1, -1};     // the second sample later
  EXPECT_FALSE(RewardsDiffer(same.data(), 2, 3));
  EXPECT_TRUE(RewardsDiffer(differ.data(), 2, 3));
  EXPECT_FALSE(RewardsDiffer(differ.data(), 1, 3));  // one sample: nothing to compare
  //                                 0     1      2     3      4     5     6      7
  const std::vector<bool> informative{false, true, false, true, true, true, false, false};
  // More informative (1, 3, 4, 5) than kept: evenly spaced among them.
  EXPECT_EQ(PickInformativeStates(informative, 2), (std::vector<size_t>{1, 4}));
  // Fewer: all of them, then the others (0, 2, 6, 7) evenly spaced.
  EXPECT_EQ(PickInformativeStates(informative, 6), (std::vector<size_t>{0, 1, 3, 4, 5, 6}));
  // Fewer candidates than kept: each list repeats.
  EXPECT_EQ(PickInformativeStates(informative, 8).size(), 8u);
  EXPECT_EQ(PickInformativeStates({true, true}, 4), (std::vector<size_t>{0, 0, 1, 1}));
  EXPECT_EQ(PickInformativeStates({false, true}, 3), (std::vector<size_t>{0, 0, 1}));
  EXPECT_TRUE(PickInformativeStates({}, 4).empty());
}

// A settings file written before a flag existed does not record it: the run had the flag's
// default, so resuming with the default is accepted and with another value refused, by flag.
TEST(RftSettings, AFlagTheRunDidNotRecordIsItsDefault) {
  const fs::path dir = TempDir("rft_settings");
  RftOptions o;
  o.init_path = (dir / "init.ckpt").string();
  o.out_path = (dir / "rft.ckpt").string();
  const std::string path = RftSettingsPath(o.out_path);
  WriteRftSettings(o, path);
  std::string json;
  {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    json = ss.str();
  }
  const size_t at = json.find("\"--ttc-reward\"");
  ASSERT_NE(at, std::string::npos) << json;
  json.erase(at, json.find('\n', at) + 1 - at);  // its line, as an older wrft wrote it
  ASSERT_EQ(json.find("--ttc-reward"), std::string::npos);
  std::ofstream(path) << json;
  EXPECT_TRUE(CheckRftSettings(o, path));
  RftOptions other = o;
  other.ttc_reward = 0.5;
  EXPECT_THAT([&] { CheckRftSettings(other, path); },  // against a run that had none
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("--ttc-reward: 0.0 when it started, 0.5 now")));
  fs::remove_all(dir);
}

TEST(Grpo, OneStepMovesTheMeanTowardsThePositiveAdvantageSample) {
  // A group of two samples of one point in 2D: one left of the mean (no collision), one right of
  // it (collision). One gradient step on the GRPO loss must move the mean to the left.
  torch::Tensor mu = torch::zeros({1, 1, 2}, torch::requires_grad());
  const torch::Tensor log_std = torch::zeros({2, 1, 2});
  const torch::Tensor samples = torch::tensor({0.0f, 1.0f, 0.0f, -1.0f}).view({2, 1, 2});
  const torch::Tensor rewards = torch::tensor({0.0f, -1.0f}).view({2, 1});
  const torch::Tensor mu_g = mu.expand({2, 1, 2});
  const torch::Tensor old = model::GaussianLogProb(samples, mu_g, log_std).detach();
  model::GrpoCoefficients c;
  c.kl = c.reference = c.entropy = 0.0;
  model::GrpoLoss(samples, mu_g, log_std, mu_g.detach(), old, rewards, c).loss.backward();
  const torch::Tensor step = -mu.grad();  // a gradient-descent step
  EXPECT_GT(step[0][0][1].item<float>(), 0.0f);        // towards y = +1, the good sample
  EXPECT_NEAR(step[0][0][0].item<float>(), 0.0f, 1e-6);  // nothing along x
}

// A curve CSV (step, then one column per figure) as rows of column -> value.
using CurveRows = std::vector<std::map<std::string, double>>;
CurveRows ReadCurve(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::vector<std::string> header;
  CurveRows rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, double> row;
    for (size_t i = 0; i < cells.size() && i < header.size(); ++i) row[header[i]] = std::stod(cells[i]);
    rows.push_back(row);
  }
  return rows;
}

TEST(Grpo, StepsAreTheDifferencesBetweenPointsAndSumBack) {
  const torch::Tensor points =
      torch::tensor({1.0f, 0.0f, 3.0f, 0.0f, 6.0f, 1.0f}).view({1, 3, 2});
  const torch::Tensor steps = model::StepsFromPoints(points);
  const torch::Tensor by_hand = torch::tensor({1.0f, 0.0f, 2.0f, 0.0f, 3.0f, 1.0f}).view({1, 3, 2});
  EXPECT_TRUE(torch::equal(steps, by_hand));
  EXPECT_TRUE(torch::equal(model::PointsFromSteps(steps), points));
}

TEST(Grpo, WithStepNoiseOneStepMovesThePointWhereTheGoodSampleTurnedAway) {
  // Two samples of three points, drawn as steps: both follow the mean to point 0, then sample A
  // steps 1 m to the left (and stays there: its last step is the mean's) and does not collide;
  // sample B steps 1 m right and collides at points 1 and 2. Over the steps, only step 1 differs
  // from the mean's, so one gradient step moves only that step, towards sample A's.
  torch::Tensor mu = torch::zeros({1, 3, 2}, torch::requires_grad());
  const torch::Tensor log_std = torch::zeros({2, 3, 2});
  const torch::Tensor samples =
      torch::tensor({0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, -1.0f, 0.0f, -1.0f})
          .view({2, 3, 2});
  const torch::Tensor rewards = torch::tensor({0.0f, 0.0f, 0.0f, 0.0f, -1.0f, -1.0f}).view({2, 3});
  const torch::Tensor mu_steps = model::StepsFromPoints(mu.expand({2, 3, 2}));
  const torch::Tensor sample_steps = model::StepsFromPoints(samples);
  const torch::Tensor old = model::GaussianLogProb(sample_steps, mu_steps, log_std).detach();
  model::GrpoCoefficients c;
  c.kl = c.reference = c.entropy = 0.0;
  model::GrpoLoss(sample_steps, mu_steps, log_std, mu_steps.detach(), old, rewards, c)
      .loss.backward();
  const torch::Tensor step = -mu.grad();
  // Step 1 = point 1 - point 0 grows towards sample A's (+1 in y) from both ends; step 2 carries
  // no preference (both samples took the mean's), so point 2 stays.
  EXPECT_GT(step[0][1][1].item<float>(), 0.0f);
  EXPECT_NEAR(step[0][0][1].item<float>(), -step[0][1][1].item<float>(), 1e-6);
  EXPECT_NEAR(step[0][2][1].item<float>(), 0.0f, 1e-6);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(step[0][j][0].item<float>(), 0.0f, 1e-6) << j;
}

// What `wrft rft` says when it refuses `o` (std::invalid_argument), or "(accepted)" when it runs.
std::string RftRefusal(const RftOptions& o, std::ostream& log) {
  try {
    RunRft(o, log);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

std::vector<float> Parameters(const std::string& checkpoint) {
  const model::WorldRftConfig cfg = model::ReadCheckpointConfig(checkpoint);
  (void)cfg;
  torch::serialize::InputArchive a;
  a.load_from(checkpoint);
  std::vector<float> out;
  for (const std::string& key : a.keys()) {
    if (key.rfind("param.", 0) != 0) continue;
    torch::Tensor t;
    a.read(key, t);
    const torch::Tensor f = t.flatten().to(torch::kFloat).contiguous();
    out.insert(out.end(), f.data_ptr<float>(), f.data_ptr<float>() + f.numel());
  }
  return out;
}

// The largest absolute change from checkpoint a to checkpoint b (one config) of the encoder's
// parameters (WorldRftImpl::EncoderParameters), of the planner's whose names start with
// ChangeByHalf's `apart_prefix` (none without it), and of all others (the rest of the planner).
struct HalvesChange {
  double encoder = 0.0, apart = 0.0, planner = 0.0;
};
// A checkpoint loaded for the rig its config names.
model::WorldRft LoadForItsRig(const std::string& checkpoint) {
  const model::WorldRftConfig cfg = model::ReadCheckpointConfig(checkpoint);
  return model::LoadCheckpoint(checkpoint,
                               harness::LayoutForRig(render::LoadRig(cfg.rig, cfg.rig_scale)));
}

// A head fit (train-variance, train-lead) from checkpoint `before` to `after` moved some of the
// parameters whose names start with head_prefix and no other, and plans the same on every sample
// of `data`; the two checkpoints' outputs on it (eval mode).
std::pair<model::PlanOutputs, model::PlanOutputs> OutputsAroundAHeadFit(
    const std::string& before_path, const std::string& after_path, const std::string& head_prefix,
    const TensorDataset& data) {
  model::WorldRft before = LoadForItsRig(before_path);
  model::WorldRft after = LoadForItsRig(after_path);
  const auto pb = before->named_parameters(), pa = after->named_parameters();
  int head_changed = 0, others_changed = 0;
  for (const auto& item : pb) {
    const bool same = torch::equal(item.value(), pa[item.key()]);
    (item.key().rfind(head_prefix, 0) == 0 ? head_changed : others_changed) += !same;
  }
  EXPECT_GT(head_changed, 0) << head_prefix;
  EXPECT_EQ(others_changed, 0) << head_prefix;
  before->eval();
  after->eval();
  torch::NoGradGuard no_grad;
  const model::PlanInputs in =
      BatchInputs(data, torch::arange(data.size()), before->config.previous_frame_input);
  std::pair<model::PlanOutputs, model::PlanOutputs> out{before->forward(in, model::kPlanOnly),
                                                        after->forward(in, model::kPlanOnly)};
  EXPECT_TRUE(torch::equal(out.first.traj, out.second.traj)) << head_prefix;
  return out;
}

HalvesChange ChangeByHalf(const std::string& a, const std::string& b,
                          const std::string& apart_prefix = "") {
  model::WorldRft na = LoadForItsRig(a), nb = LoadForItsRig(b);
  const std::vector<torch::Tensor> encoder = na->EncoderParameters();
  const auto pa = na->named_parameters(), pb = nb->named_parameters();
  HalvesChange c;
  for (const auto& item : pa) {
    const torch::Tensor& p = item.value();
    const double d = (p - pb[item.key()]).abs().max().item<double>();
    const bool is_encoder = std::any_of(encoder.begin(), encoder.end(),
                                        [&](const torch::Tensor& e) { return e.is_same(p); });
    const bool is_apart = !apart_prefix.empty() && item.key().rfind(apart_prefix, 0) == 0;
    double& slot = is_encoder ? c.encoder : is_apart ? c.apart : c.planner;
    slot = std::max(slot, d);
  }
  return c;
}

// The first `limit` smoke scenarios collected by pdm-closed into dir/data.
CollectOptions CollectSmoke(const fs::path& dir, int limit, std::ostringstream& log) {
  CollectOptions c;
  c.suite = "smoke";
  c.limit = limit;
  c.out_dir = (dir / "data").string();
  EXPECT_EQ(RunCollect(c, log), 0) << log.str();
  return c;
}

// collect --jobs 2: one progress line for the whole suite (the workers' own lines go to
// workers/collect-k.log), and the same dataset as one process.
TEST(Collect, WorkersPrintOneProgressLineAndRecordWhatOneProcessRecords) {
  const fs::path dir = TempDir("collect_jobs");
  std::ostringstream one_log, two_log;
  CollectOptions c;
  c.suite = "smoke";
  c.limit = 3;
  c.out_dir = (dir / "one").string();
  ASSERT_EQ(RunCollect(c, one_log), 0) << one_log.str();
  c.out_dir = (dir / "two").string();
  c.jobs = 2;
  c.self_exe = WRFT_EXECUTABLE;
  ASSERT_EQ(RunCollect(c, two_log), 0) << two_log.str();
  EXPECT_THAT(two_log.str(), HasSubstr("[3/3] "));
  EXPECT_THAT(two_log.str(), ::testing::Not(HasSubstr("[1/2]")));  // no per-worker counters
  EXPECT_TRUE(fs::exists(dir / "two" / "workers" / "collect-1.log"));
  const DatasetIndex a = ReadIndex((dir / "one").string()), b = ReadIndex((dir / "two").string());
  ASSERT_EQ(a.shards.size(), 3u);
  ASSERT_EQ(b.shards.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.shards[i].scenario, b.shards[i].scenario);
    EXPECT_EQ(a.shards[i].checksum, b.shards[i].checksum) << a.shards[i].scenario;
  }
}

TEST(Train, CollectTrainResumeAndRftEndToEndOnSmoke) {
  torch::set_num_threads(1);
  const fs::path dir = TempDir("e2e");
  std::ostringstream log;
  const CollectOptions c = CollectSmoke(dir, 2, log);
  // What collect wrote is what the loader reads.
  const DatasetIndex index = ReadIndex(c.out_dir);
  ASSERT_EQ(index.shards.size(), 2u);
  const TensorDataset data = LoadTensorDataset(c.out_dir, 0);
  EXPECT_EQ(data.size(), index.TotalSamples());
  EXPECT_EQ(data.rgb.sizes(), (std::vector<int64_t>{data.size(), 1, 64, 256, 3}));
  const std::vector<Sample> first = ReadShard((fs::path(c.out_dir) / index.shards[0].file).string(),
                                              index.shape);
  EXPECT_EQ(data.plan[0][7][0].item<float>(), first[0].plan[21]);
  EXPECT_EQ(data.next[0].item<int64_t>(), 1);
  // The label is PDM-Closed's plan at 0.5 s steps: about 0.5 s x speed at the first pose.
  EXPECT_NEAR(first[0].plan[0], 0.5 * first[0].speed_mps, 0.3 * first[0].speed_mps + 0.5);
  EXPECT_GT(std::count(first[0].path_mask.begin(), first[0].path_mask.end(), 1), 10);

  GeometryTrainOptions g;
  g.data_dir = c.out_dir;
  g.out_path = (dir / "geo.pt").string();
  g.steps = 4;
  g.batch = 4;
  g.threads = 1;
  ASSERT_EQ(RunTrainGeometry(g, log), 0);

  TrainOptions t;
  t.data_dirs = {c.out_dir};
  t.geometry_path = g.out_path;
  t.batch = 4;
  t.steps = 6;
  t.warmup_steps = 2;
  t.checkpoint_every = 3;
  t.threads = 1;
  t.val_every_scenario = 0;
  t.out_path = (dir / "straight.ckpt").string();
  ASSERT_EQ(RunTrain(t, log), 0);
  // Interrupted after its step-3 checkpoint (--stop-after 3, as a kill there would leave it),
  // then resumed to 6: the same parameters as the uninterrupted run, bit for bit.
  TrainOptions part = t;
  part.out_path = (dir / "resumed.ckpt").string();
  part.stop_after = 3;
  ASSERT_EQ(RunTrain(part, log), 0);
  EXPECT_NE(Parameters(part.out_path), Parameters(t.out_path));
  part.stop_after = 0;
  part.resume = true;
  ASSERT_EQ(RunTrain(part, log), 0);
  EXPECT_EQ(Parameters(part.out_path), Parameters(t.out_path));
  EXPECT_GT(Parameters(t.out_path).size(), 100000u);
  // --speed-change-weight reaches the loss: the same run weighting braking frames ends elsewhere.
  TrainOptions weighted = t;
  weighted.out_path = (dir / "weighted.ckpt").string();
  weighted.speed_change_weight = 4.0;
  ASSERT_EQ(RunTrain(weighted, log), 0);
  EXPECT_NE(Parameters(weighted.out_path), Parameters(t.out_path));
  // --turn-weight too: adding it to that run moves it elsewhere again (smoke's turns).
  TrainOptions turned = weighted;
  turned.out_path = (dir / "turned.ckpt").string();
  turned.turn_weight = 4.0;
  ASSERT_EQ(RunTrain(turned, log), 0);
  EXPECT_NE(Parameters(turned.out_path), Parameters(weighted.out_path));

  // train-variance fits the variance head alone: every other parameter and the mean plan stay
  // the checkpoint's bit for bit, and the expert's plan becomes likelier under the Gaussian.
  VarianceFitOptions v;
  v.data_dirs = {c.out_dir};
  v.init_path = t.out_path;
  v.out_path = (dir / "variance.ckpt").string();
  v.steps = 30;
  v.batch = 8;
  v.threads = 1;
  ASSERT_EQ(RunTrainVariance(v, log), 0);
  {
    const auto [ob, oa] = OutputsAroundAHeadFit(t.out_path, v.out_path, "variance_head.", data);
    torch::NoGradGuard no_grad;
    const torch::Tensor expert =
        BatchTargets(data, torch::arange(data.size())).traj.narrow(-1, 0, 2);
    auto nll = [&](const model::PlanOutputs& o) {
      return -model::GaussianLogProb(expert, o.traj.narrow(-1, 0, 2), o.traj_log_std)
                  .mean()
                  .item<double>();
    };
    EXPECT_LT(nll(oa), nll(ob) - 0.1) << nll(oa) << " vs " << nll(ob);
  }

  // train-lead fits the lead head alone on a checkpoint that has one: every other parameter and
  // the plans stay the checkpoint's bit for bit and the lead loss on the data falls; a checkpoint
  // without the head is refused, naming it.
  {
    VarianceFitOptions none = v;
    none.out_path = (dir / "lead_none.ckpt").string();
    EXPECT_THAT([&] { RunTrainLead(none, log); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("has no lead head")));
    TrainOptions with_lead = t;
    with_lead.config = "tiny_previous_frame_lead";
    with_lead.init_path = t.out_path;
    with_lead.geometry_path.clear();
    with_lead.steps = 2;
    with_lead.out_path = (dir / "with_lead.ckpt").string();
    ASSERT_EQ(RunTrain(with_lead, log), 0);
    VarianceFitOptions l = v;
    l.init_path = with_lead.out_path;
    l.out_path = (dir / "lead_fit.ckpt").string();
    l.lr = 3e-3;
    ASSERT_EQ(RunTrainLead(l, log), 0);
    {
      const auto [ob, oa] =
          OutputsAroundAHeadFit(with_lead.out_path, l.out_path, "lead_head.", data);
      torch::NoGradGuard no_grad;
      const torch::Tensor label = BatchTargets(data, torch::arange(data.size())).lead;
      const double loss_before = model::LeadLoss(ob.lead, label).item<double>();
      const double loss_after = model::LeadLoss(oa.lead, label).item<double>();
      EXPECT_LT(loss_after, loss_before) << loss_after << " vs " << loss_before;
    }

    // --trainable encoder,lead_head: the encoder and the lead head move, every other parameter
    // (the planner) stays --init's bit for bit; a name the network does not have is refused.
    TrainOptions part = with_lead;
    part.init_path = with_lead.out_path;
    part.trainable = "encoder,lead_head";
    part.out_path = (dir / "encoder_lead.ckpt").string();
    ASSERT_EQ(RunTrain(part, log), 0);
    const HalvesChange moved = ChangeByHalf(with_lead.out_path, part.out_path, "lead_head.");
    EXPECT_GT(moved.encoder, 1e-6);
    EXPECT_GT(moved.apart, 0.0);     // the lead head
    EXPECT_EQ(moved.planner, 0.0);   // the rest of the planner, bit for bit
    TrainOptions unknown = part;
    unknown.trainable = "encoder,planner_typo";
    unknown.out_path = (dir / "unknown.ckpt").string();
    EXPECT_THAT([&] { RunTrain(unknown, log); },
                ThrowsMessage<std::invalid_argument>(
                    AllOf(HasSubstr("--trainable"), HasSubstr("planner_typo"),
                          HasSubstr("lead_head"))));
  }

  // previous_frame_input: the imitation checkpoint widens into the config with the previous
  // frame, training moves the difference channels' stem weights (the previous frame reaches the
  // loss), and GRPO runs on its states, non-reactive and reactive.
  {
    TrainOptions widened = t;
    widened.config = "tiny_previous_frame";
    widened.init_path = t.out_path;
    widened.geometry_path.clear();
    widened.steps = 2;
    widened.out_path = (dir / "previous.ckpt").string();
    ASSERT_EQ(RunTrain(widened, log), 0);
    model::WorldRft net = LoadForItsRig(widened.out_path);
    ASSERT_TRUE(net->config.previous_frame_input);
    const torch::Tensor stem = net->backbone->stem->ptr(0)->parameters()[0];
    ASSERT_EQ(stem.size(1), 6);
    EXPECT_GT(stem.narrow(1, 3, 3).abs().max().item<double>(), 0.0);
    for (bool reactive : {false, true}) {
      RftOptions rp;
      rp.init_path = widened.out_path;
      rp.suite = "smoke";
      rp.limit = 1;
      rp.out_path = (dir / (reactive ? "rft_previous_r.ckpt" : "rft_previous.ckpt")).string();
      rp.iterations = 1;
      rp.states_per_iteration = 2;
      rp.states_per_episode = 2;
      rp.threads = 1;
      rp.reactive = reactive;
      std::ostringstream rp_log;
      ASSERT_EQ(RunRft(rp, rp_log), 0) << rp_log.str();
      const std::vector<float> after = Parameters(rp.out_path);
      for (float v : after) ASSERT_TRUE(std::isfinite(v));
      EXPECT_EQ(after.size(), Parameters(widened.out_path).size());
      EXPECT_EQ(ReadCurve(fs::path(rp.out_path).replace_extension("").string() + ".rft.csv").size(),
                1u);
    }
  }

  RftOptions r;
  r.init_path = t.out_path;
  r.suite = "smoke";
  r.limit = 1;
  r.out_path = (dir / "rft.ckpt").string();
  r.iterations = 2;
  r.states_per_iteration = 4;
  r.states_per_episode = 4;
  r.threads = 1;
  r.checkpoint_every = 1;
  ASSERT_EQ(RunRft(r, log), 0) << log.str();
  EXPECT_THAT(log.str(), HasSubstr("iteration 2/2"));
  EXPECT_TRUE(fs::exists(dir / "rft.rft.csv"));
  // --resume with another objective is refused, naming each flag that differs; with the same
  // flags (more iterations, another thread count) it continues.
  EXPECT_TRUE(fs::exists(dir / "rft.rft.json"));
  {
    RftOptions other = r;
    other.resume = true;
    other.iterations = 3;
    other.speed_spread = 0.4;
    other.at_fault_reward = true;
    std::ostringstream other_log;
    const std::string refusal = RftRefusal(other, other_log);
    EXPECT_THAT(refusal, HasSubstr("--speed-spread: 0.0 when it started, 0.4 now"));
    EXPECT_THAT(refusal, HasSubstr("--at-fault-reward: false when it started, true now"));
    EXPECT_THAT(refusal, HasSubstr("rft.rft.json"));
    RftOptions same = r;
    same.resume = true;
    same.iterations = 3;
    same.threads = 2;
    std::ostringstream same_log;
    ASSERT_EQ(RunRft(same, same_log), 0) << same_log.str();
    EXPECT_THAT(same_log.str(), HasSubstr("resuming"));
    EXPECT_THAT(same_log.str(), HasSubstr("iteration 3/3"));
  }
  EXPECT_TRUE(fs::exists(dir / "rft.rft.png"));
  // --expert-anchor: PDM-Closed labels every recorded state and the plan is pulled to its plan:
  // over one iteration's epochs (the same states) the logged distance falls. Without the term
  // nothing would move the mean plan there: no sample collides on smoke's first scenario and the
  // plan starts at the reference. Refused with --reactive, by flag.
  {
    RftOptions anchored = r;
    anchored.out_path = (dir / "rft_anchor.ckpt").string();
    anchored.iterations = 1;
    anchored.epochs = 4;
    anchored.lr = 1e-3;
    anchored.expert_anchor = 10.0;
    std::ostringstream anchored_log;
    ASSERT_EQ(RunRft(anchored, anchored_log), 0) << anchored_log.str();
    EXPECT_THAT(anchored_log.str(), HasSubstr("squared distance to PDM-Closed's plan"));
    const CurveRows curve =
        ReadCurve(fs::path(anchored.out_path).replace_extension("").string() + ".rft.csv");
    ASSERT_EQ(curve.size(), 1u);
    EXPECT_EQ(curve[0].at("sample_collision_rate"), 0.0);
    const double first = curve[0].at("expert_l2"), last = curve[0].at("expert_l2_last_epoch");
    EXPECT_GT(first, 0.0);
    EXPECT_LT(last, 0.99 * first) << first << " -> " << last;
    EXPECT_EQ(ReadCurve(dir / "rft.rft.csv")[0].count("expert_l2"), 0u);
    RftOptions reactive_anchor = anchored;
    reactive_anchor.reactive = true;
    reactive_anchor.out_path = (dir / "rft_anchor_r.ckpt").string();
    std::ostringstream refused_log;
    EXPECT_THAT(RftRefusal(reactive_anchor, refused_log), HasSubstr("--expert-anchor"));
  }
  // --pdms-reward with --pdms-reward-only: each sample's PDMS against its window on its last
  // point and nothing else, so the mean reward over every point is W x the samples' mean PDMS / T
  // (logged as sample_pdms, a score in (0, 1]). Refused with --reactive, without a weight, and
  // beside a per-point term, by flag.
  {
    RftOptions scored = r;
    scored.out_path = (dir / "rft_pdms.ckpt").string();
    scored.iterations = 1;
    scored.pdms_reward = 2.0;
    scored.pdms_reward_only = true;
    std::ostringstream scored_log;
    ASSERT_EQ(RunRft(scored, scored_log), 0) << scored_log.str();
    EXPECT_THAT(scored_log.str(), HasSubstr("reward (alone): 2 x each sample's PDMS"));
    const CurveRows curve =
        ReadCurve(fs::path(scored.out_path).replace_extension("").string() + ".rft.csv");
    ASSERT_EQ(curve.size(), 1u);
    const double pdms = curve[0].at("sample_pdms");
    EXPECT_GT(pdms, 0.0);
    EXPECT_LE(pdms, 1.0);
    const int T = model::ReadCheckpointConfig(r.init_path).traj_points;
    EXPECT_NEAR(curve[0].at("mean_reward"), 2.0 * pdms / T, 1e-5);
    EXPECT_EQ(ReadCurve(dir / "rft.rft.csv")[0].count("sample_pdms"), 0u);
    std::ostringstream refused_log;
    RftOptions reactive_scored = scored;
    reactive_scored.reactive = true;
    reactive_scored.out_path = (dir / "rft_pdms_r.ckpt").string();
    EXPECT_THAT(RftRefusal(reactive_scored, refused_log), HasSubstr("--pdms-reward"));
    RftOptions only_alone = r;
    only_alone.out_path = (dir / "rft_pdms_only.ckpt").string();
    only_alone.pdms_reward_only = true;
    EXPECT_THAT(RftRefusal(only_alone, refused_log), HasSubstr("--pdms-reward W"));
    RftOptions only_beside = scored;
    only_beside.out_path = (dir / "rft_pdms_beside.ckpt").string();
    only_beside.offroad_reward = true;
    EXPECT_THAT(RftRefusal(only_beside, refused_log), HasSubstr("--offroad-reward"));
  }
  // --informative-states: every window of the iteration's episodes is a candidate, its group drawn
  // and rewarded as the update will; the kept groups have an advantage at least as often as the
  // candidates do (with more informative candidates than states kept: all of them), and the
  // update's groups are the ones judged at the pick. Refused with --reactive, by flag.
  {
    RftOptions picky = r;
    picky.out_path = (dir / "rft_informative.ckpt").string();
    picky.iterations = 1;
    picky.speed_spread = 0.8;
    picky.ttc_reward = 0.5;
    picky.informative_states = true;
    std::ostringstream picky_log;
    ASSERT_EQ(RunRft(picky, picky_log), 0) << picky_log.str();
    const CurveRows curve =
        ReadCurve(fs::path(picky.out_path).replace_extension("").string() + ".rft.csv");
    ASSERT_EQ(curve.size(), 1u);
    const double kept = curve[0].at("informative_share");
    const double candidates = curve[0].at("candidate_informative_share");
    std::cerr << "informative: kept " << kept << ", candidates " << candidates << "\n";
    EXPECT_GT(candidates, 0.0);
    EXPECT_LT(candidates, 1.0);
    EXPECT_GE(kept, candidates);
    const scenarios::ScenarioSpec first = scenarios::LoadSuite("smoke", 1).scenarios.at(0);
    const int windows = harness::PlanningWindows(first.duration_s, first.planning_period_s);
    if (candidates * windows >= picky.states_per_iteration) {
      EXPECT_EQ(kept, 1.0) << windows;
    }
    EXPECT_EQ(ReadCurve(dir / "rft.rft.csv")[0].count("informative_share"), 0u);
    RftOptions reactive_picky = picky;
    reactive_picky.reactive = true;
    reactive_picky.ttc_reward = 0.0;  // refused with --reactive on its own
    reactive_picky.out_path = (dir / "rft_informative_r.ckpt").string();
    std::ostringstream refused_log;
    EXPECT_THAT(RftRefusal(reactive_picky, refused_log), HasSubstr("--informative-states"));
  }
  // --plan-blend: the episodes drive the blended plans and the samples are rewarded blended; the
  // run ends elsewhere than the same run without it (other states, other rewards), and the same
  // seed gives the same checkpoint. Refused with --reactive.
  {
    RftOptions blended = r;
    blended.iterations = 1;
    blended.informative_states = true;
    blended.offroad_reward = true;
    RftOptions plain = blended;
    plain.out_path = (dir / "rft_unblended.ckpt").string();
    blended.plan_blend = 0.5;
    std::vector<std::vector<float>> runs;
    for (const char* name : {"rft_blended_a.ckpt", "rft_blended_b.ckpt"}) {
      blended.out_path = (dir / name).string();
      std::ostringstream blended_log;
      ASSERT_EQ(RunRft(blended, blended_log), 0) << blended_log.str();
      EXPECT_THAT(blended_log.str(), HasSubstr("samples rewarded as executed"));
      runs.push_back(Parameters(blended.out_path));
    }
    EXPECT_EQ(runs[0], runs[1]);
    std::ostringstream plain_log;
    ASSERT_EQ(RunRft(plain, plain_log), 0) << plain_log.str();
    EXPECT_NE(Parameters(plain.out_path), runs[0]);
    RftOptions reactive_blend = blended;
    reactive_blend.reactive = true;
    reactive_blend.informative_states = false;
    reactive_blend.offroad_reward = false;
    reactive_blend.out_path = (dir / "rft_blended_r.ckpt").string();
    std::ostringstream refused_log;
    EXPECT_THAT(RftRefusal(reactive_blend, refused_log), HasSubstr("--plan-blend"));
    // --plan-shape: the episodes drive the blended plans shaped for the tracker: other states
    // than the blend alone gives, so another checkpoint. Refused with --reactive.
    RftOptions shaped = blended;
    shaped.plan_shape = 2;
    shaped.out_path = (dir / "rft_shaped.ckpt").string();
    std::ostringstream shaped_log;
    ASSERT_EQ(RunRft(shaped, shaped_log), 0) << shaped_log.str();
    EXPECT_THAT(shaped_log.str(), HasSubstr("plans shaped for the tracker in 2 steps"));
    EXPECT_NE(Parameters(shaped.out_path), runs[0]);
    RftOptions reactive_shape = reactive_blend;
    reactive_shape.plan_blend = 0.0;
    reactive_shape.plan_shape = 2;
    std::ostringstream shape_refused_log;
    EXPECT_THAT(RftRefusal(reactive_shape, shape_refused_log), HasSubstr("--plan-shape"));
  }
  // --reactive: states in reactive traffic, each sample rewarded against its own SUMO fork
  // (G + 1 = 11 forks per state); the same seed gives the same checkpoint, bit for bit.
  RftOptions reactive = r;
  reactive.reactive = true;
  reactive.iterations = 1;
  reactive.states_per_iteration = 2;
  reactive.states_per_episode = 2;
  std::vector<std::vector<float>> runs;
  for (const char* name : {"rft_reactive_a.ckpt", "rft_reactive_b.ckpt"}) {
    std::ostringstream reactive_log;
    reactive.out_path = (dir / name).string();
    ASSERT_EQ(RunRft(reactive, reactive_log), 0) << reactive_log.str();
    EXPECT_THAT(reactive_log.str(), HasSubstr("22 forks"));
    runs.push_back(Parameters(reactive.out_path));
  }
  EXPECT_EQ(runs[0], runs[1]);
  // --exploration steps: from the same checkpoint (the same spread per point or step), the last
  // point of a sample strays about sqrt(T) = 2.8 times as far from the mean plan as with
  // independent points.
  std::vector<double> last_point_spread;
  for (bool step_noise : {false, true}) {
    RftOptions one = r;
    one.iterations = 1;
    one.step_noise = step_noise;
    one.out_path = (dir / (step_noise ? "rft_steps.ckpt" : "rft_points.ckpt")).string();
    std::ostringstream one_log;
    ASSERT_EQ(RunRft(one, one_log), 0) << one_log.str();
    EXPECT_THAT(one_log.str(),
                HasSubstr(step_noise ? "samples: Gaussian steps" : "samples: Gaussian points"));
    for (float v : Parameters(one.out_path)) ASSERT_TRUE(std::isfinite(v));
    const CurveRows curve =
        ReadCurve(fs::path(one.out_path).replace_extension("").string() + ".rft.csv");
    ASSERT_EQ(curve.size(), 1u);
    last_point_spread.push_back(curve[0].at("last_point_spread_m"));
    // The logged gradient norm (before clipping) says whether the update moved anything: zero
    // exactly when the planner came back unchanged (every group rewarded alike at the reference).
    const double grad_norm = curve[0].at("grad_norm");
    ASSERT_TRUE(std::isfinite(grad_norm));
    EXPECT_EQ(grad_norm > 0.0, Parameters(one.out_path) != Parameters(r.init_path)) << grad_norm;
  }
  EXPECT_GT(last_point_spread[0], 0.0);
  EXPECT_GT(last_point_spread[1], 2.0 * last_point_spread[0]);
  EXPECT_LT(last_point_spread[1], 4.0 * last_point_spread[0]);
  // wrft average: two imitation runs of one architecture averaged element by element;
  // one input is refused, and so is a file that is no checkpoint, by name.
  {
    AverageOptions avg;
    avg.inputs = {t.out_path, (dir / "weighted.ckpt").string()};
    avg.out_path = (dir / "rft_average.ckpt").string();
    std::ostringstream avg_log;
    ASSERT_EQ(RunAverage(avg, avg_log), 0);
    const std::vector<float> a = Parameters(avg.inputs[0]), b = Parameters(avg.inputs[1]),
                             mean = Parameters(avg.out_path);
    ASSERT_EQ(mean.size(), a.size());
    ASSERT_NE(a, b);
    for (size_t k = 0; k < a.size(); ++k) ASSERT_NEAR(mean[k], 0.5f * (a[k] + b[k]), 1e-6f) << k;
    AverageOptions one = avg;
    one.inputs.resize(1);
    EXPECT_THROW(RunAverage(one, avg_log), std::invalid_argument);
    // --best 1 with a validation run per input: the input whose run scored higher, alone, bit
    // for bit; the ranking is recorded beside it. Runs that cannot be compared are refused.
    auto write_run = [&](const std::string& name, const std::string& checkpoint, double pdms,
                         const std::string& suite, int finished) {
      const fs::path run = dir / name;
      fs::create_directories(run);
      std::ofstream(run / "summary.json")
          << "{\"suite\": \"" << suite << "\", \"mode\": \"closed-loop-nonreactive\", \"seed\": 0, "
          << "\"policy\": \"worldrft:" << fs::path(checkpoint).filename().string() << "\", "
          << "\"scenarios_planned\": 3, \"scenarios_finished\": " << finished << ", "
          << "\"mean\": {\"score\": " << pdms << ", \"epdms\": 0.5, \"failed_scenarios\": 0}}\n";
      return run.string();
    };
    AverageOptions best = avg;
    best.out_path = (dir / "rft_best.ckpt").string();
    best.best = 1;
    best.validation_runs = {write_run("val_a", avg.inputs[0], 0.61, "navval", 3),
                            write_run("val_b", avg.inputs[1], 0.64, "navval", 3)};
    std::ostringstream best_log;
    ASSERT_EQ(RunAverage(best, best_log), 0) << best_log.str();
    EXPECT_EQ(Parameters(best.out_path), b);
    EXPECT_THAT(best_log.str(), HasSubstr("* 0.6400"));
    EXPECT_TRUE(fs::exists(dir / "rft_best.average.json"));
    auto refusal = [&](AverageOptions bad) {
      try {
        RunAverage(bad, best_log);
      } catch (const std::invalid_argument& e) {
        return std::string(e.what());
      }
      return std::string("(accepted)");
    };
    AverageOptions swapped = best;  // each run names the other's checkpoint
    std::swap(swapped.validation_runs[0], swapped.validation_runs[1]);
    EXPECT_THAT(refusal(swapped), HasSubstr("val_b ran policy 'worldrft:weighted.ckpt'"));
    AverageOptions unfinished = best;
    unfinished.validation_runs[1] = write_run("val_c", avg.inputs[1], 0.9, "navval", 2);
    EXPECT_THAT(refusal(unfinished), HasSubstr("val_c is unfinished (2 of 3"));
    AverageOptions other_suite = best;
    other_suite.validation_runs[1] = write_run("val_d", avg.inputs[1], 0.9, "navtest", 3);
    EXPECT_THAT(refusal(other_suite), HasSubstr("val_d ran suite 'navtest'"));
    AverageOptions no_runs = best;
    no_runs.validation_runs.clear();
    EXPECT_THAT(refusal(no_runs), HasSubstr("--validation"));
    AverageOptions too_many = best;
    too_many.best = 3;
    EXPECT_THAT(refusal(too_many), HasSubstr("--best 3 must lie in 1..2"));
    AverageOptions junk = avg;
    junk.inputs[1] = (dir / "rft_points.rft.csv").string();
    EXPECT_THAT([&] { RunAverage(junk, avg_log); },  // a CSV is not a checkpoint
                ThrowsMessage<model::CheckpointError>(HasSubstr("rft_points.rft.csv")));
  }
  // --speed-spread: the same point noise plus each sample driven at 1 + z times the mean plan's
  // speed, z ~ N(0, 0.5^2): where the mean plan drives, the last point strays about 0.4 of its
  // length (E|z|), far more than 0.22 m of per-point jitter; the update stays finite.
  {
    RftOptions speed = r;
    speed.iterations = 1;
    speed.speed_spread = 0.5;
    speed.out_path = (dir / "rft_speed.ckpt").string();
    std::ostringstream speed_log;
    ASSERT_EQ(RunRft(speed, speed_log), 0) << speed_log.str();
    EXPECT_THAT(speed_log.str(), HasSubstr("speed scaled by 1 + N(0, 0.5"));
    for (float v : Parameters(speed.out_path)) ASSERT_TRUE(std::isfinite(v));
    const CurveRows curve =
        ReadCurve(fs::path(speed.out_path).replace_extension("").string() + ".rft.csv");
    ASSERT_EQ(curve.size(), 1u);
    EXPECT_GT(curve[0].at("last_point_spread_m"), 3.0 * last_point_spread[0]);
    // A one-iteration variant of `speed`: it runs, says what it does, and stays finite.
    auto run_variant = [&](RftOptions v, const std::string& name, const std::string& says) {
      v.out_path = (dir / name).string();
      std::ostringstream v_log;
      ASSERT_EQ(RunRft(v, v_log), 0) << v_log.str();
      EXPECT_THAT(v_log.str(), HasSubstr(says));
      speed_log << v_log.str();
      for (float p : Parameters(v.out_path)) ASSERT_TRUE(std::isfinite(p));
    };
    // --along-plan-ratio: the objective moves the plan only in speed (what that moves is
    // model_test's; smoke's groups may not collide at all); not with --exploration steps.
    RftOptions along = speed;
    along.along_plan_ratio = true;
    run_variant(along, "rft_along.ckpt", "ratios along the plan");
    // --exact-retime: the speed samples re-timed along the mean's path; only with the ratios
    // along the plan.
    RftOptions retime = along;
    retime.exact_retime = true;
    run_variant(retime, "rft_retime.ckpt", "(re-timed along the path)");
    retime.along_plan_ratio = false;
    EXPECT_THROW(RunRft(retime, speed_log), std::invalid_argument);
    along.step_noise = true;
    EXPECT_THROW(RunRft(along, speed_log), std::invalid_argument);
    // --reference-heading: the headings held to the reference too.
    RftOptions heading = speed;
    heading.reference_heading = true;
    run_variant(heading, "rft_heading.ckpt", "holds the headings too");
    // --progress-reward with --std-floor, and --reference-across: they run, say so, stay finite;
    // a NaN weight is refused naming its flag.
    RftOptions progress = retime;
    progress.along_plan_ratio = true;
    progress.progress_reward = 0.5;
    progress.std_floor = 0.3;
    progress.reference_across = 1.0;
    progress.lateral_spread = 0.5;
    progress.offroad_reward = true;
    progress.offroad_weight = 0.5;
    progress.ttc_reward = 0.5;
    progress.reverse_reward = 0.5;
    progress.standing_forward_m = 0.2;
    progress.behind_start_penalty = 10.0;
    run_variant(progress, "rft_progress.ckpt", "x EP, group std floored at 0.3");
    EXPECT_THAT(speed_log.str(), HasSubstr("min -0.5 from 0.25 m behind the start"));
    EXPECT_THAT(speed_log.str(), HasSubstr("straight ahead where it stands, chords under 0.2 m"));
    EXPECT_THAT(speed_log.str(), HasSubstr("x the mean plan's squared distance behind its start"));
    // --reverse-tolerance without --reverse-reward: refused, by name.
    RftOptions tolerance_alone = progress;
    tolerance_alone.reverse_reward = 0.0;
    tolerance_alone.reverse_tolerance_m = 0.0;
    EXPECT_THAT(RftRefusal(tolerance_alone, speed_log), HasSubstr("--reverse-tolerance"));
    // The terms that read the log's futures, each alone with --reactive: refused, by name.
    RftOptions reactive_plain = progress;
    reactive_plain.offroad_reward = false;
    reactive_plain.offroad_weight = 1.0;
    reactive_plain.ttc_reward = 0.0;
    reactive_plain.reverse_reward = 0.0;
    reactive_plain.reactive = true;
    RftOptions reverse_reactive = reactive_plain;
    reverse_reactive.reverse_reward = progress.reverse_reward;
    EXPECT_THAT(RftRefusal(reverse_reactive, speed_log), HasSubstr("--reverse-reward"));
    RftOptions ttc_reactive = reactive_plain;
    ttc_reactive.ttc_reward = progress.ttc_reward;
    EXPECT_THAT(RftRefusal(ttc_reactive, speed_log), HasSubstr("--ttc-reward"));
    EXPECT_THAT(speed_log.str(), HasSubstr("leaving the drivable area (costing 0.5)"));
    EXPECT_THAT(speed_log.str(), HasSubstr("min -0.5 where NAVSIM's TTC fails"));
    EXPECT_THAT(speed_log.str(), HasSubstr("x the offset across the reference path"));
    EXPECT_THAT(speed_log.str(), HasSubstr("samples shifted sideways by N(0, 0.5^2) m"));
    // --offroad-weight without --offroad-reward, or not above 0: refused, by name.
    RftOptions weight_alone = progress;
    weight_alone.offroad_reward = false;
    EXPECT_THAT(RftRefusal(weight_alone, speed_log), HasSubstr("--offroad-weight"));
    weight_alone.offroad_reward = true;
    weight_alone.offroad_weight = 0.0;
    EXPECT_THAT(RftRefusal(weight_alone, speed_log), HasSubstr("--offroad-weight"));
    // --lateral-spread credits its shifts across the plan: refused without the along-plan ratio.
    RftOptions lateral = progress;
    lateral.along_plan_ratio = false;
    lateral.exact_retime = false;
    EXPECT_THAT(RftRefusal(lateral, speed_log), HasSubstr("--along-plan-ratio"));
    progress.progress_reward = std::nan("");
    EXPECT_THAT(RftRefusal(progress, speed_log), HasSubstr("--progress-reward"));
    speed.speed_spread = std::nan("");
    EXPECT_THROW(RunRft(speed, speed_log), std::invalid_argument);
  }
  // Bad input: a dataset with no index, an imitation run without its geometry prior.
  TrainOptions bad = t;
  bad.data_dirs = {(dir / "nowhere").string()};
  bad.out_path = (dir / "bad.ckpt").string();
  EXPECT_THROW(RunTrain(bad, log), DatasetError);
  bad.data_dirs = {c.out_dir};
  bad.geometry_path.clear();
  try {
    RunTrain(bad, log);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("--geometry"));
  }
}

// Runs a shell command line, returning its exit status and its output (stdout and stderr).
int Shell(const std::string& command, std::string* output) {
  const std::string line = "bash -c '" + command + "' 2>&1";
  FILE* pipe = popen(line.c_str(), "r");
  if (pipe == nullptr) return -1;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) output->append(buf, n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// c10d over loopback: two `wrft train` ranks (one thread each) end with the parameters of one
// process that splits the same global batch into two micro-batches (float tolerance 1e-5: the
// two gradients are summed in another order); a rank that leaves makes the other fail with one
// error instead of hanging.
TEST(DataParallel, TwoRanksOnLoopbackTrainAsOneProcessWithTwoMicroBatches) {
  torch::set_num_threads(1);
  const fs::path dir = TempDir("ddp");
  std::ostringstream log;
  const CollectOptions c = CollectSmoke(dir, 1, log);
  GeometryTrainOptions g;
  g.data_dir = c.out_dir;
  g.out_path = (dir / "geo.pt").string();
  g.steps = 2;
  g.batch = 2;
  g.threads = 1;
  ASSERT_EQ(RunTrainGeometry(g, log), 0);

  const std::string exe = WRFT_EXECUTABLE;
  const std::string common = exe + " train --data " + c.out_dir + " --geometry " + g.out_path +
                             " --batch 4 --steps 3 --warmup 1 --threads 1 --checkpoint-every 3 ";
  // Port from the process id, so parallel test runs do not collide.
  const std::string master = "127.0.0.1:" + std::to_string(20000 + getpid() % 20000);
  std::string out;
  ASSERT_EQ(Shell(common + "--micro-batches 2 --out " + (dir / "one.ckpt").string(), &out), 0) << out;
  const std::string two = (dir / "two.ckpt").string();
  ASSERT_EQ(Shell("(" + common + "--out " + two + " --rank 1 --world-size 2 --master " + master +
                      " > " + (dir / "rank1.log").string() + " 2>&1) & " + common + "--out " +
                      two + " --rank 0 --world-size 2 --master " + master + "; r0=$?; wait $!; r1=$?; " +
                      "echo ranks $r0 $r1; [ $r0 = 0 ] && [ $r1 = 0 ]",
                  &out),
            0)
      << out;
  EXPECT_THAT(out, HasSubstr("2 rank(s) x 1 micro-batch(es) of 2"));
  const std::vector<float> a = Parameters((dir / "one.ckpt").string());
  const std::vector<float> b = Parameters(two);
  ASSERT_EQ(a.size(), b.size());
  double max_diff = 0.0;
  for (size_t i = 0; i < a.size(); ++i) max_diff = std::max<double>(max_diff, std::abs(a[i] - b[i]));
  EXPECT_LT(max_diff, 1e-5);
  // And the training moved them (the comparison is not of two untouched initialisations).
  EXPECT_GT(a.size(), 100000u);

  // RFT with two ranks: rank r drives the job's episodes r, r + 2 and the group noise is seeded
  // per state in the job, so two ranks update as one process does on the same states: the same
  // reward curve (relative tolerance 1e-5) and the same update (below), and the replicas
  // identical bit for bit. --speed-spread draws samples that stop short of where the mean plan
  // collides, so the group rewards differ and the GRPO objective is not 0 (where a group's rewards
  // are all equal the update is exactly 0: at mu = mu_ref the KL and entropy gradients cancel;
  // on demonstrations where the barely trained policy's samples all collided with its mean, the
  // earlier flags gave no update at all). One iteration of one epoch: in a second epoch or
  // iteration the ratio clip turns on or off with the rounding of the two gradient sums (with
  // --speed-spread 92 % of the ratios were clipped in a second epoch), which moves the update by
  // more than the rounding; the earlier run at lr 1e-3 saw a second iteration's closed-loop state
  // go elsewhere (KL 11.6381 against 11.6376). With --tune-encoder, every parameter moves.
  const std::string rft = exe + " rft --init " + (dir / "one.ckpt").string() +
                          " --suite smoke --iterations 1 --states 4 --states-per-episode 2 " +
                          "--lr 1e-3 --seed 1 --threads 1 --checkpoint-every 1 --tune-encoder " +
                          "--epochs 1 --speed-spread 0.4 ";
  out.clear();
  ASSERT_EQ(Shell(rft + "--out " + (dir / "rft1.ckpt").string(), &out), 0) << out;
  out.clear();
  const std::string rft2 = rft + "--world-size 2 --rank-checkpoints --master " + master +
                           " --out " + (dir / "rft.ckpt").string();
  ASSERT_EQ(Shell("(" + rft2 + " --rank 1 > /dev/null 2>&1) & " + rft2 +
                      " --rank 0; r0=$?; wait $!; r1=$?; [ $r0 = 0 ] && [ $r1 = 0 ]",
                  &out),
            0)
      << out;
  EXPECT_THAT(out, HasSubstr("iteration 1/1"));
  EXPECT_EQ(Parameters((dir / "rft.ckpt").string()), Parameters((dir / "rft.rank1.ckpt").string()));
  EXPECT_TRUE(fs::exists(dir / "rft.rft.csv"));
  EXPECT_FALSE(fs::exists(dir / "rft.rank1.rft.csv"));  // rank 0 alone logs
  const std::vector<float> init = Parameters((dir / "one.ckpt").string());
  const std::vector<float> single = Parameters((dir / "rft1.ckpt").string());
  const std::vector<float> ranks = Parameters((dir / "rft.ckpt").string());
  ASSERT_EQ(single.size(), ranks.size());
  // Adam divides by the gradient's own scale, so a component whose gradient is nearly 0 moves by
  // about lr in the direction of its rounding: compare the displacements as vectors instead.
  double diff2 = 0.0, moved2 = 0.0;
  size_t differ = 0, moved_n = 0;
  for (size_t i = 0; i < single.size(); ++i) {
    differ += std::abs(single[i] - ranks[i]) > 1e-5;
    moved_n += std::abs(single[i] - init[i]) > 1e-5;
    diff2 += std::pow(static_cast<double>(single[i]) - ranks[i], 2);
    moved2 += std::pow(static_cast<double>(single[i]) - init[i], 2);
  }
  EXPECT_GT(std::sqrt(moved2), 0.1);  // the update moved the network (lr 1e-3, one epoch)
  // Measured: the displacements differ by 1.4 % of their length (0.01 of 0.71), and 217 of the
  // 532,940 moved parameters (0.04 %) by more than 1e-5; a wrong average (a sum, one rank's gradient, a rank's
  // own states in the other's noise) moves most parameters elsewhere.
  EXPECT_LT(std::sqrt(diff2), 0.02 * std::sqrt(moved2))
      << std::sqrt(diff2) << " of " << std::sqrt(moved2);
  EXPECT_LT(differ, moved_n / 100) << differ << " of " << moved_n << " moved parameters differ";
  const CurveRows one_curve = ReadCurve(dir / "rft1.rft.csv");
  const CurveRows two_curve = ReadCurve(dir / "rft.rft.csv");
  ASSERT_EQ(one_curve.size(), 1u);
  ASSERT_EQ(two_curve.size(), 1u);
  double reward_sum = 0.0;
  for (size_t k = 0; k < 1; ++k) {
    for (const char* column : {"mean_reward", "sample_collision_rate", "episode_pdms", "kl"}) {
      EXPECT_NEAR(one_curve[k].at(column), two_curve[k].at(column),
                  1e-5 * std::max(1.0, std::abs(one_curve[k].at(column))))
          << column << " " << k;
    }
    reward_sum += one_curve[k].at("mean_reward");
  }
  EXPECT_LT(reward_sum, 0.0);  // some samples collided: a real GRPO signal
  EXPECT_GT(ChangeByHalf((dir / "one.ckpt").string(), (dir / "rft1.ckpt").string()).encoder, 1e-4);
  // By default GRPO moves the planner only: the encoder stays --init's bit for bit. A run that
  // tuned the encoder, resumed without --tune-encoder, is refused by name.
  const std::string planner_only = exe + " rft --init " + (dir / "one.ckpt").string() +
                                   " --suite smoke --states 4 --states-per-episode 2 --lr 1e-3 " +
                                   "--seed 1 --threads 1 --speed-spread 0.4 ";
  out.clear();
  ASSERT_EQ(Shell(planner_only + "--iterations 1 --out " + (dir / "frozen.ckpt").string(), &out), 0)
      << out;
  const HalvesChange moved =
      ChangeByHalf((dir / "one.ckpt").string(), (dir / "frozen.ckpt").string());
  EXPECT_EQ(moved.encoder, 0.0);
  EXPECT_GT(moved.planner, 1e-4);
  out.clear();
  EXPECT_NE(Shell(planner_only + "--iterations 3 --resume --out " + (dir / "rft1.ckpt").string(), &out), 0);
  EXPECT_THAT(out, HasSubstr("resume it with that flag")) << out;

  // A rank killed (SIGKILL) while training: the other fails within the timeout, naming itself.
  out.clear();
  const std::string killed = (dir / "killed.ckpt").string();
  const std::string r0_log = (dir / "killed.rank0.log").string();
  const std::string long_run = exe + " train --data " + c.out_dir + " --geometry " + g.out_path +
                               " --batch 4 --steps 400 --warmup 1 --threads 1 --log-every 1 " +
                               "--checkpoint-every 1000 --out " + killed + " ";
  const int rc_killed = Shell(
      "(" + long_run + "--rank 1 --world-size 2 " +
          "--dist-timeout 20 --master " + master + " > /dev/null 2>&1) & r1=$!; " +
          "(" + long_run + "--rank 0 --world-size 2 " +
          "--dist-timeout 20 --master " + master + " > " + r0_log + " 2>&1) & r0=$!; " +
          "for i in $(seq 600); do grep -q \"step 2/\" " + r0_log + " && break; sleep 0.1; done; " +
          "kill -9 $r1; start=$(date +%s); wait $r0; rc=$?; echo rank0-exit $rc after " +
          "$(( $(date +%s) - start )) s; cat " + r0_log + "; exit $rc",
      &out);
  EXPECT_NE(rc_killed, 0) << out;
  EXPECT_THAT(out, HasSubstr("step 2/400"));  // killed while training, not before
  EXPECT_THAT(out, HasSubstr("data-parallel rank 0 of 2"));
  EXPECT_THAT(out, ::testing::Not(HasSubstr("step 400/400")));

  // Rank 1 leaves after its first step; rank 0 must fail at its next collective, naming itself.
  out.clear();
  const int rc = Shell("(" + common + "--out " + (dir / "dead.ckpt").string() +
                           " --rank 1 --world-size 2 --dist-timeout 20 --stop-after 1 --master " +
                           master + " > /dev/null 2>&1) & " + common + "--out " +
                           (dir / "dead.ckpt").string() + " --rank 0 --world-size 2 --dist-timeout 20 --master " +
                           master + "; r0=$?; wait; exit $r0",
                       &out);
  EXPECT_NE(rc, 0) << out;
  EXPECT_THAT(out, HasSubstr("data-parallel rank 0 of 2"));
  // A rank outside the world is a usage error naming the flag.
  out.clear();
  EXPECT_NE(Shell(common + "--out " + (dir / "x.ckpt").string() + " --rank 2 --world-size 2", &out), 0);
  EXPECT_THAT(out, HasSubstr("--rank / RANK 2 is not in 0 .. 1"));
}

}  // namespace
}  // namespace wrft::train
