#include "core/trajectory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace wrft {
namespace {

using ::testing::HasSubstr;

Trajectory Straight(int n) {
  std::vector<TrajectoryPoint> poses;
  for (int i = 0; i < n; ++i) poses.push_back({0.0, 5.0 * (i + 1), 0.0, 0.0});
  return Trajectory::FromPoses(poses, 0.5);
}

TEST(Trajectory, FromPosesSetsNavsimTimes) {
  const Trajectory t = Straight(8);
  ASSERT_EQ(t.size(), 8u);
  EXPECT_DOUBLE_EQ(t[0].t_s, 0.5);
  EXPECT_DOUBLE_EQ(t[7].t_s, 4.0);
  EXPECT_EQ(t.Validate(), "");
}

TEST(Trajectory, RejectsEmpty) {
  EXPECT_THAT(Trajectory().Validate(), HasSubstr("0 poses"));
  EXPECT_THAT(Straight(1).Validate(2), HasSubstr("needs at least 2"));
}

TEST(Trajectory, RejectsNonFinite) {
  for (int field = 0; field < 4; ++field) {
    std::vector<TrajectoryPoint> pts = Straight(3).points();
    double* f[] = {&pts[1].t_s, &pts[1].x_m, &pts[1].y_m, &pts[1].yaw_rad};
    *f[field] = field % 2 ? std::numeric_limits<double>::quiet_NaN()
                          : std::numeric_limits<double>::infinity();
    const std::string why = Trajectory(pts).Validate();
    EXPECT_THAT(why, HasSubstr("pose 1 field")) << field;
    EXPECT_THAT(why, HasSubstr("not finite")) << field;
  }
}

TEST(Trajectory, RejectsNonIncreasingTime) {
  std::vector<TrajectoryPoint> pts = Straight(4).points();
  pts[2].t_s = pts[1].t_s;
  EXPECT_THAT(Trajectory(pts).Validate(), HasSubstr("pose 2 time"));
  pts[2].t_s = pts[1].t_s - 0.1;
  EXPECT_THAT(Trajectory(pts).Validate(), HasSubstr("not after the previous"));
  EXPECT_THROW(Trajectory(pts).ValidateOrThrow("plan.json"), std::invalid_argument);
  try {
    Trajectory(pts).ValidateOrThrow("plan.json");
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("plan.json: pose 2"));
  }
}

}  // namespace
}  // namespace wrft
