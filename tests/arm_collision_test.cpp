// Capsule–box collision on hand-computed cases: segment–box distances, the shelf unit's solid
// parts (boards, back panel, open front) and the arm's capsules following FK.
#include "robot/arm/arm_collision.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ab {
namespace {

using V = Eigen::Vector3d;

SolidBox unitCube(double yaw_rad = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(yaw_rad, V::UnitZ()));
  return makeSolidBox(pose, V(1, 1, 1));
}

TEST(ArmCollision, SegmentBoxDistancesByHand) {
  const SolidBox box = unitCube();
  EXPECT_NEAR(segmentBoxDistance(V(3, -2, 0), V(3, 5, 0), box), 2.0, 1e-9);  // parallel face
  EXPECT_NEAR(segmentBoxDistance(V(2, 2, -5), V(2, 2, 5), box), std::sqrt(2.0), 1e-9);  // edge
  EXPECT_NEAR(segmentBoxDistance(V(3, 3, 3), V(5, 6, 7), box), std::sqrt(12.0), 1e-9);  // end
  EXPECT_EQ(segmentBoxDistance(V(-5, 0.5, 0.5), V(5, 0.5, 0.5), box), 0.0);             // through
  // Rotated by 45°: the corner sticks out to x = √2; the closest point of x = 2 is (2, 0, 0).
  const SolidBox turned = unitCube(std::numbers::pi / 4);
  EXPECT_NEAR(segmentBoxDistance(V(2, -1, 0), V(2, 1, 0), turned), 2.0 - std::sqrt(2.0), 1e-9);
}

TEST(ArmCollision, CapsuleOverlapUsesTheRadius) {
  const SolidBox box = unitCube();
  EXPECT_TRUE(overlaps({V(1.05, -1, 0), V(1.05, 1, 0), 0.06, "a"}, box));
  EXPECT_FALSE(overlaps({V(1.07, -1, 0), V(1.07, 1, 0), 0.06, "b"}, box));
}

// A unit along x at the origin, 0.5 deep, open towards +y; boards at 0.54 and 1.04 (top
// surfaces), 0.02 thick; the top at 1.5.
ShelfUnit testUnit() {
  ShelfUnit u;
  u.center_m = {0.0, 0.0};
  u.size_m = {4.0, 0.5};
  u.front_yaw_rad = std::numbers::pi / 2;
  u.height_m = 1.5;
  u.board_heights_m = {0.54, 1.04};
  return u;
}

bool hits(const Capsule& c, const std::vector<SolidBox>& solids) {
  return firstCollision({c}, solids).has_value();
}

TEST(ArmCollision, ShelfIsOpenAtTheFrontBetweenTheBoards) {
  const std::vector<SolidBox> s = shelfSolids(testUnit(), 0.02);
  ASSERT_EQ(s.size(), 6u);  // two boards, top, back, two ends
  // A horizontal reach into the front at block height (0.575) clears both boards.
  EXPECT_FALSE(hits({V(0, 0.6, 0.575), V(0, 0.05, 0.575), 0.02, "reach"}, s));
  // 1 cm lower with the same radius it scrapes the board's top surface (0.555 − 0.02 < 0.54).
  EXPECT_TRUE(hits({V(0, 0.6, 0.555), V(0, 0.05, 0.555), 0.02, "low"}, s));
  // Under the board: its lower surface is at 0.52.
  EXPECT_FALSE(hits({V(0, 0.6, 0.49), V(0, 0.05, 0.49), 0.02, "under"}, s));
  EXPECT_TRUE(hits({V(0, 0.6, 0.51), V(0, 0.05, 0.51), 0.02, "under_close"}, s));
  // Through the back panel (on the −y side, y ∈ [−0.25, −0.23]).
  EXPECT_TRUE(hits({V(0, 0.1, 0.7), V(0, -0.3, 0.7), 0.01, "back"}, s));
  EXPECT_FALSE(hits({V(0, 0.1, 0.7), V(0, -0.21, 0.7), 0.01, "near_back"}, s));
  // A vertical poke down through the lower board.
  EXPECT_TRUE(hits({V(0, 0, 0.8), V(0, 0, 0.3), 0.01, "down"}, s));
}

TEST(ArmCollision, BackPanelFollowsTheFront) {
  ShelfUnit u = testUnit();
  u.front_yaw_rad = -std::numbers::pi / 2;  // open towards −y: back on +y
  const std::vector<SolidBox> s = shelfSolids(u, 0.02);
  EXPECT_FALSE(hits({V(0, 0.1, 0.7), V(0, -0.3, 0.7), 0.01, "front"}, s));
  EXPECT_TRUE(hits({V(0, -0.1, 0.7), V(0, 0.3, 0.7), 0.01, "back"}, s));
}

TEST(ArmCollision, CapsulesFollowTheLinksInTheWorld) {
  const ArmModel m = tiagoSteelArm();
  JointVector q;
  q << 0.35, 1.3, -0.2, 0, -0.2, 0, 0, 0;
  const ArmFrames f = forwardKinematics(m, q);
  const Pose2 pose{2.0, -1.0, std::numbers::pi / 2};
  const Eigen::Isometry3d base = baseInWorld(m, pose);
  const std::vector<Capsule> c = armCapsules(m, f, 0.045, base);
  ASSERT_EQ(c.size(), 9u);
  // Upper arm from arm_1's origin to arm_2's, in the world: rotate base_link by +90° and lift.
  const V a = f.link[1].translation();
  EXPECT_NEAR(c[0].a_m.x(), 2.0 - a.y(), 1e-12);
  EXPECT_NEAR(c[0].a_m.y(), -1.0 + a.x(), 1e-12);
  EXPECT_NEAR(c[0].a_m.z(), a.z() + 0.0985, 1e-12);
  EXPECT_NEAR((c[0].b_m - base * f.link[2].translation()).norm(), 0.0, 1e-12);
  // The fingers sit symmetrically about the grasp point, 0.045 + 0.004 m out along x of front.
  const V mid = 0.5 * (c[7].a_m + c[8].a_m);
  EXPECT_NEAR((mid - base * (f.front * V(0, 0, -0.1291))).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c[7].a_m - c[8].a_m).norm(), 2 * 0.049, 1e-12);
}

}  // namespace
}  // namespace ab
