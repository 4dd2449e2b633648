// The store's solids near a base pose in base_link (the grasp machine's collision obstacles):
// placed by the inverse of the base pose, grown horizontally by the margin, far ones left out.
#include <gtest/gtest.h>

#include <numbers>

#include "robot/stack/arm_obstacles.hpp"

namespace ab {
namespace {

TEST(ArmObstacles, SolidsInBaseLinkGrownAndFarOnesLeftOut) {
  const Eigen::Vector3d half(0.5, 0.1, 0.2);
  auto box = [&](double x, double y, double z) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translate(Eigen::Vector3d(x, y, z));
    return makeSolidBox(p, half);
  };
  // The base at (2, 1) facing +y, base_link 0.1 m above the floor; a box 0.8 m ahead of it
  // (world (2, 1.8)) and one 5 m away.
  const std::vector<SolidBox> world = {box(2.0, 1.8, 0.6), box(7.0, 1.0, 0.6)};
  const Pose2 base{2.0, 1.0, std::numbers::pi / 2};
  const std::vector<SolidBox> near = solidsNearBase(world, base, 0.1, 1.5, 0.02);
  ASSERT_EQ(near.size(), 1u);
  // Ahead is base_link +x; the box's long side (world x) lies along base_link y.
  const Eigen::Vector3d c = near[0].pose.translation();
  EXPECT_NEAR(c.x(), 0.8, 1e-12);
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
  EXPECT_NEAR(c.z(), 0.5, 1e-12);
  EXPECT_NEAR(near[0].half_m.x(), 0.52, 1e-12);
  EXPECT_NEAR(near[0].half_m.z(), 0.2, 1e-12);  // grown horizontally only
  EXPECT_NEAR(near[0].bounds.sizes().x(), 2 * 0.12, 1e-9);
  EXPECT_NEAR(near[0].bounds.sizes().y(), 2 * 0.52, 1e-9);
}

}  // namespace
}  // namespace ab
