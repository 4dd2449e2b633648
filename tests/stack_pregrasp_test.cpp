// The pre-grasp pose beside a shelf front: the arm's working place (block ahead-left of the
// base), for units facing either way and turned, and the fallback when the place is blocked.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robot/stack/pregrasp.hpp"

namespace ab {
namespace {

constexpr double kPi = std::numbers::pi;

ShelfUnit unit(double cx, double cy, double yaw, double front_yaw) {
  ShelfUnit u;
  u.center_m = {cx, cy};
  u.size_m = {4.0, 0.5};
  u.yaw_rad = yaw;
  u.front_yaw_rad = front_yaw;
  return u;
}

bool anywhere(const Eigen::Vector2d&) { return true; }

TEST(Pregrasp, BesideAShelfFacingMinusY) {
  // The grasp test's scene: front at y = 0.45, block 0.125 m behind it at (0.5, 0.575); the
  // base stands at the origin facing +x, 0.45 m from the front, the block 0.5 m ahead.
  const ShelfUnit u = unit(0.0, 0.70, 0.0, -kPi / 2);
  AutonomyParams p;
  const auto pose = shelfPregraspPose({0.5, 0.575}, u, p, anywhere);
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->x_m, 0.0, 1e-12);
  EXPECT_NEAR(pose->y_m, 0.0, 1e-12);
  EXPECT_NEAR(pose->yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(shelfFront(u, {0.5, 0.575}).depth_m, 0.125, 1e-12);
}

TEST(Pregrasp, BesideAShelfFacingPlusYTheRobotFacesMinusX) {
  // The unit at y = -0.7 faces +y, front at y = -0.45, the block 0.15 m behind it. Shelf on the
  // left means heading -x; the block 0.5 m ahead puts the base at x = 1.5, 0.45 m off the front.
  const ShelfUnit u = unit(0.0, -0.70, 0.0, kPi / 2);
  AutonomyParams p;
  const auto pose = shelfPregraspPose({1.0, -0.6}, u, p, anywhere);
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->x_m, 1.5, 1e-12);
  EXPECT_NEAR(pose->y_m, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(pose->yaw_rad), kPi, 1e-12);
}

TEST(Pregrasp, TurnedUnit) {
  // A unit turned by 90°: its long side along y, front facing +x at x = 0.25.
  const ShelfUnit u = unit(0.0, 0.0, kPi / 2, 0.0);
  AutonomyParams p;
  const auto pose = shelfPregraspPose({0.15, 1.0}, u, p, anywhere);
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->x_m, 0.25 + 0.45, 1e-12);  // 0.45 m out from the front
  EXPECT_NEAR(pose->y_m, 1.0 - 0.5, 1e-12);    // heading +y, the block 0.5 m ahead
  EXPECT_NEAR(pose->yaw_rad, kPi / 2, 1e-12);
}

TEST(Pregrasp, ShiftsAlongTheFrontWhenBlockedAndGivesUp) {
  const ShelfUnit u = unit(0.0, 0.70, 0.0, -kPi / 2);
  AutonomyParams p;
  // Everything with x < 0.08 is blocked: the first valid shift is 0.1 m (block 0.4 m ahead).
  const auto pose =
      shelfPregraspPose({0.5, 0.575}, u, p, [](const Eigen::Vector2d& q) { return q.x() > 0.08; });
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->x_m, 0.1, 1e-12);
  EXPECT_FALSE(shelfPregraspPose({0.5, 0.575}, u, p, [](const Eigen::Vector2d&) { return false; }));
}

TEST(Pregrasp, ShelfUnitAt) {
  StorePlan w;
  w.shelves = {unit(0.0, 0.70, 0.0, -kPi / 2), unit(0.0, -0.70, 0.0, kPi / 2)};
  EXPECT_EQ(shelfUnitAt(w, 0.5, 0.575), &w.shelves[0]);
  EXPECT_EQ(shelfUnitAt(w, 1.9, -0.9), &w.shelves[1]);
  EXPECT_EQ(shelfUnitAt(w, 0.0, 0.0), nullptr);
  EXPECT_EQ(shelfUnitAt(w, 2.1, 0.7), nullptr);
}

}  // namespace
}  // namespace ab

namespace ab {
namespace {

// A pose at the origin facing +x along a front at y = 0.45 (the shelf on the left).
TEST(PregraspApproach, BehindThePoseOnTheFrontsLine) {
  const Pose2 pose{0.0, 0.0, 0.0};
  // From behind and below (an aisle's far side, x < 0): 0.6 m behind the pose.
  const auto behind = shelfApproachPoint(pose, {-2.0, -1.5}, 0.6, anywhere);
  ASSERT_TRUE(behind.has_value());
  EXPECT_NEAR(behind->x(), -0.6, 1e-12);
  EXPECT_NEAR(behind->y(), 0.0, 1e-12);
  // From ahead, even on the line: behind all the same, so the base arrives facing +x.
  for (const Eigen::Vector2d& from : {Eigen::Vector2d(3.0, -1.0), Eigen::Vector2d(0.2, 0.0)}) {
    const auto a = shelfApproachPoint(pose, from, 0.6, anywhere);
    ASSERT_TRUE(a.has_value());
    EXPECT_NEAR(a->x(), -0.6, 1e-12);
  }
  // Already on the line behind the pose within 0.1 m, not farther than the approach (+0.1 m):
  // no approach point, the way on is along the front already; beyond it, one again.
  EXPECT_FALSE(shelfApproachPoint(pose, {-0.65, 0.09}, 0.6, anywhere));
  EXPECT_TRUE(shelfApproachPoint(pose, {-0.75, 0.09}, 0.6, anywhere));
  EXPECT_TRUE(shelfApproachPoint(pose, {-0.65, 0.11}, 0.6, anywhere));
  EXPECT_FALSE(shelfApproachPoint(pose, {0.1, -0.05}, 0.6, anywhere));  // 0.1 m past it
  EXPECT_FALSE(shelfApproachPoint(pose, {-2.0, -1.5}, 0.0, anywhere));
}

TEST(PregraspApproach, TurnedPoseAndBlockedSegments) {
  const Pose2 pose{1.0, 2.0, kPi / 2};  // facing +y
  // Everything below y = 1.55 is blocked: 0.6 m behind (y = 1.4) is not free, 0.3 m is.
  const auto free_above = [](const Eigen::Vector2d& q) { return q.y() > 1.55; };
  const auto half = shelfApproachPoint(pose, {0.0, 0.0}, 0.6, free_above);
  ASSERT_TRUE(half.has_value());
  EXPECT_NEAR(half->x(), 1.0, 1e-12);
  EXPECT_NEAR(half->y(), 1.7, 1e-12);
  // A blocked stretch between an approach point and the pose also rules the point out.
  const auto gap = [](const Eigen::Vector2d& q) { return std::abs(q.y() - 1.8) > 0.02; };
  EXPECT_FALSE(shelfApproachPoint(pose, {0.0, 0.0}, 0.6, gap));
}

}  // namespace
}  // namespace ab
