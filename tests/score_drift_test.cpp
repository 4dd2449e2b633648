// Tests for sim/score/drift: final position distance and wrapped heading difference.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/score/drift.hpp"

namespace ab {
namespace {

TEST(FinalDrift, DistanceAndWrappedHeading) {
  const Drift d = finalDrift(Pose2{3, 4, 3.0}, Pose2{0, 0, -3.0});
  EXPECT_DOUBLE_EQ(d.distance_m, 5.0);
  // 3 − (−3) = 6 rad wraps to 6 − 2π: the short way round, not 6 rad.
  EXPECT_NEAR(d.heading_rad, 6.0 - 2.0 * std::numbers::pi, 1e-12);
}

TEST(FinalDrift, UsesLastPoses) {
  const std::vector<Pose2> truth = {{0, 0, 0}, {1, 1, 0.5}};
  const std::vector<Pose2> odom = {{0, 0, 0}, {0.5, 0.7, 0.2}, {1.0, 1.1, 0.4}};
  const Drift d = finalDrift(truth, odom);
  EXPECT_NEAR(d.distance_m, 0.1, 1e-12);
  EXPECT_NEAR(d.heading_rad, 0.1, 1e-12);
}

TEST(FinalDrift, EmptyIsNotMeasured) {
  const std::vector<Pose2> one = {{1, 2, 3}};
  EXPECT_TRUE(std::isnan(finalDrift(std::span<const Pose2>{}, one).distance_m));
  EXPECT_TRUE(std::isnan(finalDrift(one, std::span<const Pose2>{}).heading_rad));
}

TEST(OdometryToWorld, ThroughTrueStart) {
  // Robot starts at (−5, 0) facing +y; odometry says 1 m forward: the world sees (−5, 1).
  const Pose2 w = odometryToWorld(Pose2{-5, 0, std::numbers::pi / 2}, Pose2{1, 0, 0});
  EXPECT_NEAR(w.x_m, -5.0, 1e-12);
  EXPECT_NEAR(w.y_m, 1.0, 1e-12);
  EXPECT_NEAR(w.yaw_rad, std::numbers::pi / 2, 1e-12);
}

}  // namespace
}  // namespace ab
