// Back-projection of blob centroids onto the shelf board planes, with true and with wrong pose
// beliefs, and the fusion of repeated sightings.
#include <gtest/gtest.h>

#include "robot/perception/block_map.hpp"

namespace ab {
namespace {

// One shelf unit along x at y = 3.7 (spans 3.45 .. 3.95), boards at 0.54 and 1.04 m.
StorePlan plan() {
  StorePlan w;
  ShelfUnit u;
  u.center_m = {4.0, 3.7};
  u.size_m = {15.0, 0.5};
  u.front_yaw_rad = -1.5707963267948966;
  u.board_heights_m = {0.54, 1.04};
  w.shelves.push_back(u);
  return w;
}

const HeadJoints kJoints{0.35, 0.0, -0.35};
const CameraParams kCamera{};

Eigen::Vector2d pixelOf(const Pose2& pose, const Eigen::Vector3d& p) {
  const PinholeIntrinsics k = PinholeIntrinsics::fromParams(kCamera);
  return *projectPoint(k, cameraInWorld(pose, kJoints), p);
}

TEST(BlockLocalizer, RecoversBlockCentresOnBothBoards) {
  const BlockLocalizer loc(plan(), kCamera, PerceptionParams{});
  const Pose2 pose{1.0, 2.4, 0.3};
  for (const Eigen::Vector3d& block :
       {Eigen::Vector3d(2.62, 3.589, 0.575), Eigen::Vector3d(3.505, 3.589, 1.075)}) {
    const Eigen::Vector2d uv = pixelOf(pose, block);
    const auto s = loc.locate(pose, kJoints, uv.x(), uv.y());
    ASSERT_TRUE(s);
    EXPECT_LT((s->position_m - block).norm(), 1e-9);
    const Eigen::Vector3d cam = cameraInWorld(pose, kJoints).translation();
    EXPECT_NEAR(s->range_m, (block - cam).norm(), 1e-9);
  }
}

TEST(BlockLocalizer, PoseBeliefErrorsBecomeLocalisationErrors) {
  const BlockLocalizer loc(plan(), kCamera, PerceptionParams{});
  const Pose2 truth{1.0, 2.4, 0.3};
  const Eigen::Vector3d block(2.62, 3.589, 0.575);
  const Eigen::Vector2d uv = pixelOf(truth, block);
  // A translation error of the belief moves the estimate by exactly that much.
  const auto shifted = loc.locate({1.1, 2.35, 0.3}, kJoints, uv.x(), uv.y());
  ASSERT_TRUE(shifted);
  EXPECT_LT((shifted->position_m - (block + Eigen::Vector3d(0.1, -0.05, 0.0))).norm(), 1e-9);
  // A heading error rotates it about the believed camera's vertical axis: with the camera at the
  // same place, the horizontal distance is kept and the bearing turns by the error.
  const Pose2 turned{1.0, 2.4, 0.32};
  const auto rotated = loc.locate(turned, kJoints, uv.x(), uv.y());
  ASSERT_TRUE(rotated);
  const Eigen::Vector3d c = cameraInWorld(turned, kJoints).translation();
  const Eigen::Vector3d c0 = cameraInWorld(truth, kJoints).translation();
  const Eigen::Vector2d d_true = (block - c0).head<2>(),
                        d_est = (rotated->position_m - c).head<2>();
  EXPECT_NEAR(d_est.norm(), d_true.norm(), 1e-9);
  EXPECT_NEAR(std::atan2(d_est.y(), d_est.x()) - std::atan2(d_true.y(), d_true.x()), 0.02, 1e-9);
}

TEST(BlockLocalizer, RaysThatMissEveryShelfGiveNothing) {
  const BlockLocalizer loc(plan(), kCamera, PerceptionParams{});
  // Facing -y, away from the shelf: the board planes are met over the empty floor.
  EXPECT_FALSE(loc.locate({1.0, 2.4, -1.5707963267948966}, kJoints, 120.0, 100.0));
}

TEST(BlockMap, FusesNearSightingsWeightedByInverseSquareRange) {
  BlockMap map(0.15);
  map.add({{1.0, 2.0, 0.575}, 1.0});
  map.add({{1.05, 2.0, 0.575}, 2.0});  // weight 1/4
  map.add({{1.5, 2.0, 0.575}, 1.0});   // 0.5 m away: another block
  ASSERT_EQ(map.blocks().size(), 2u);
  EXPECT_NEAR(map.blocks()[0].position_m.x(), (1.0 + 0.25 * 1.05) / 1.25, 1e-12);
  EXPECT_EQ(map.blocks()[0].sightings, 2);
  EXPECT_DOUBLE_EQ(map.blocks()[1].position_m.x(), 1.5);
}

}  // namespace
}  // namespace ab
