// The simulated arm against the true world: a grasp succeeds with the block between the open
// fingers, misses when the base stands 3 cm off, fails when a link went through a board, and a
// held block dropped over the basket is collected.
#include <gtest/gtest.h>

#include "sim/world/arm_sim.hpp"

namespace ab {
namespace {

constexpr double kDt = 0.032;

JointVector preset(const ArmPreset& p) {
  JointVector q;
  q[0] = 0.35;
  for (int i = 0; i < 7; ++i) q[i + 1] = p[i];
  return q;
}

ArmCommand commandOf(const ArmPreset& p, double finger_m) {
  ArmCommand c;
  c.joints = toJointArray(preset(p));
  c.finger_m = finger_m;
  return c;
}

// Steps until the arm has stopped and the fingers are at rest; returns the time.
double settle(ArmSim& sim, double t, const Pose2& base) {
  for (int k = 0; k < 2000; ++k) {
    const double before = sim.fingerM();
    sim.step(t, kDt, base);
    t += kDt;
    if (!sim.reading().moving && sim.fingerM() == before) break;
  }
  return t;
}

struct Fixture {
  ArmModel model = tiagoSteelArm();
  ArmParams params;
  ArmPhysicsParams physics;
  World world;
  Pose2 base{1.0, 2.0, 0.3};
  // One block exactly where grab_high puts the grasp point, as seen from `base`.
  Fixture() {
    const Eigen::Vector3d c =
        baseInWorld(model, base) *
        forwardKinematics(model, preset(params.grab_high)).grasp.translation();
    world.blocks.push_back({{c.x(), c.y(), c.z()}, 0.07});
  }
};

TEST(ArmSim, GraspBetweenOpenFingersHoldsAndBasketCollects) {
  Fixture f;
  ArmSim sim(f.model, f.physics, f.world, preset(f.params.arm_out), 0.045);
  sim.command(commandOf(f.params.grab_high, 0.045), 0.0);
  double t = settle(sim, 0.0, f.base);
  sim.command(commandOf(f.params.grab_high, 0.0), t);
  t = settle(sim, t, f.base);
  ASSERT_EQ(sim.graspOutcomes().size(), 1u);
  EXPECT_TRUE(sim.graspOutcomes()[0].success) << sim.graspOutcomes()[0].reason;
  EXPECT_EQ(sim.heldBlock(), 0);
  EXPECT_TRUE(sim.reading().gripper_stalled);
  EXPECT_NEAR(sim.fingerM(), 0.035 - 0.0002, 1e-12);  // on the block's faces
  sim.command(commandOf(f.params.basket, 0.0), t);
  t = settle(sim, t, f.base);
  EXPECT_EQ(sim.blockFates()[0], BlockFate::Held);
  sim.command(commandOf(f.params.basket, 0.045), t);
  settle(sim, t, f.base);
  EXPECT_EQ(sim.blockFates()[0], BlockFate::InBasket);
  EXPECT_EQ(sim.blocksInBasket(), 1);
  EXPECT_EQ(sim.collisions(), 0);
}

TEST(ArmSim, BaseOffByThreeCentimetresMisses) {
  Fixture f;
  // The fingers close along front x, which grab_high points mostly along base −x.
  const Pose2 off = f.base.compose({0.03, 0.0, 0.0});
  ArmSim sim(f.model, f.physics, f.world, preset(f.params.arm_out), 0.045);
  sim.command(commandOf(f.params.grab_high, 0.045), 0.0);
  double t = settle(sim, 0.0, off);
  sim.command(commandOf(f.params.grab_high, 0.0), t);
  settle(sim, t, off);
  ASSERT_EQ(sim.graspOutcomes().size(), 1u);
  EXPECT_FALSE(sim.graspOutcomes()[0].success);
  EXPECT_EQ(sim.graspOutcomes()[0].reason, "miss");
  EXPECT_NEAR(sim.graspOutcomes()[0].miss_m, 0.03, 1e-9);
  EXPECT_EQ(sim.blockFates()[0], BlockFate::OnShelf);
  EXPECT_EQ(sim.fingerM(), 0.0);  // closed on nothing
  EXPECT_FALSE(sim.reading().gripper_stalled);
}

TEST(ArmSim, LinkThroughABoardFailsTheGrasp) {
  Fixture f;
  // A shelf board whose top surface is at the block's centre: the lower finger goes through it.
  const auto& c = f.world.blocks[0].center_m;
  ShelfUnit u;
  u.center_m = {c[0], c[1]};
  u.size_m = {1.0, 1.0};
  u.height_m = 3.0;
  u.board_heights_m = {c[2]};
  f.world.shelves.push_back(u);
  ArmSim sim(f.model, f.physics, f.world, preset(f.params.arm_out), 0.045);
  sim.command(commandOf(f.params.grab_high, 0.045), 0.0);
  double t = settle(sim, 0.0, f.base);
  EXPECT_GE(sim.collisions(), 1);
  sim.command(commandOf(f.params.grab_high, 0.0), t);
  settle(sim, t, f.base);
  ASSERT_EQ(sim.graspOutcomes().size(), 1u);
  EXPECT_EQ(sim.graspOutcomes()[0].reason, "collision");
  EXPECT_EQ(sim.blockFates()[0], BlockFate::OnShelf);
}

TEST(ArmSim, ClosedGripperDoesNotGrasp) {
  Fixture f;
  ArmSim sim(f.model, f.physics, f.world, preset(f.params.arm_out), 0.0);
  sim.command(commandOf(f.params.grab_high, 0.02), 0.0);  // half open: 0.04 m < the block
  double t = settle(sim, 0.0, f.base);
  sim.command(commandOf(f.params.grab_high, 0.0), t);
  settle(sim, t, f.base);
  ASSERT_EQ(sim.graspOutcomes().size(), 1u);
  EXPECT_EQ(sim.graspOutcomes()[0].reason, "not_open");
}

}  // namespace
}  // namespace ab

namespace ab {
namespace {

// Webots' motors (ArmCommand::joint_speed): each joint follows its own target on its own, at
// most at its set speed and under the P controller (10/s x error), so a slow joint lags a fast
// one instead of arriving with it, and both settle on their targets.
TEST(ArmSim, TrackingMovesEachJointAtItsOwnSpeed) {
  Fixture f;
  const JointVector start = preset(f.params.arm_out);
  ArmSim sim(f.model, f.physics, f.world, start, 0.045);
  ArmCommand cmd;
  cmd.joints = toJointArray(start);
  cmd.joints[1] = start[1] + 1.0;  // arm_1: 1 rad at 0.5 rad/s
  cmd.joints[4] = start[4] + 1.0;  // arm_4: 1 rad at 2 rad/s
  cmd.finger_m = 0.045;
  ArmJointArray speed{};
  speed[1] = 0.5;
  speed[4] = 2.0;
  cmd.joint_speed = speed;
  sim.command(cmd, 0.0);
  double t = 0.0;
  for (int k = 0; k < 16; ++k, t += kDt) sim.step(t, kDt, f.base);  // 0.512 s
  // At their caps until near the target: arm_1 has covered 0.256 rad, arm_4 has nearly arrived.
  EXPECT_NEAR(sim.joints()[1] - start[1], 0.5 * 0.512, 1e-9);
  EXPECT_GT(sim.joints()[4] - start[4], 0.9);
  EXPECT_TRUE(sim.reading().moving);
  for (int k = 0; k < 200; ++k, t += kDt) sim.step(t, kDt, f.base);
  EXPECT_NEAR(sim.joints()[1], start[1] + 1.0, 1e-3);
  EXPECT_NEAR(sim.joints()[4], start[4] + 1.0, 1e-3);
  EXPECT_EQ(sim.joints()[2], start[2]);  // speed 0: a joint not asked to move stays
}

}  // namespace
}  // namespace ab
