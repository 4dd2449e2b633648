// Tests for sim/score/trajectory_length: hand-computed path lengths and running distances.
#include <gtest/gtest.h>

#include <vector>

#include "sim/score/trajectory_length.hpp"

namespace ab {
namespace {

TEST(PathLength, ThreeFourFiveThenBack) {
  const std::vector<Pose2> poses = {{0, 0, 0}, {3, 4, 1.0}, {3, 0, -2.0}};
  EXPECT_DOUBLE_EQ(pathLength(poses), 9.0);  // 5 + 4; yaw plays no part
  const std::vector<Eigen::Vector2d> points = {{0, 0}, {3, 4}, {3, 0}};
  EXPECT_DOUBLE_EQ(pathLength(points), 9.0);
}

TEST(PathLength, FewerThanTwoPosesIsZero) {
  EXPECT_EQ(pathLength(std::span<const Pose2>{}), 0.0);
  const std::vector<Pose2> one = {{7, 8, 0}};
  EXPECT_EQ(pathLength(one), 0.0);
}

TEST(CumulativeDistance, RunningSum) {
  const std::vector<Pose2> poses = {{0, 0, 0}, {3, 4, 0}, {3, 0, 0}, {3, 0, 0}};
  const std::vector<double> d = cumulativeDistance(poses);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0], 0.0);
  EXPECT_DOUBLE_EQ(d[1], 5.0);
  EXPECT_DOUBLE_EQ(d[2], 9.0);
  EXPECT_DOUBLE_EQ(d[3], 9.0);  // standing still adds nothing
  EXPECT_TRUE(cumulativeDistance(std::span<const Pose2>{}).empty());
}

}  // namespace
}  // namespace ab
