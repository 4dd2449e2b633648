// Inverse kinematics: round trips through FK on random reachable targets (seeded), joint limits,
// orientation constraints, a clear "unreachable", and determinism.
#include "robot/arm/arm_ik.hpp"

#include <gtest/gtest.h>

#include "robot/rng/rng.hpp"

namespace ab {
namespace {

JointVector randomJoints(const ArmModel& m, Rng& rng) {
  JointVector q;
  for (int i = 0; i < kArmJointCount; ++i) q[i] = rng.uniform(m.joints[i].lower, m.joints[i].upper);
  return q;
}

JointVector armOut(double torso_m) {
  JointVector q;
  q << torso_m, 1.3, -0.2, 0, -0.2, 0, 0, 0;  // the reference project's arm_out preset
  return q;
}

void expectWithinLimits(const ArmModel& m, const JointVector& q) {
  for (int i = 0; i < kArmJointCount; ++i) {
    EXPECT_GE(q[i], m.joints[i].lower) << m.joints[i].name;
    EXPECT_LE(q[i], m.joints[i].upper) << m.joints[i].name;
  }
}

// Targets are FK images of random joint vectors, so each is reachable by construction.
TEST(ArmIk, PositionRoundTripsOnRandomReachableTargets) {
  const ArmModel m = tiagoSteelArm();
  Rng rng(20240501);
  int solved = 0;
  for (int k = 0; k < 40; ++k) {
    const JointVector truth = randomJoints(m, rng);
    IkTarget t;
    t.position_m = forwardKinematics(m, truth).grasp.translation();
    const IkResult r = solveIk(m, t, armOut(truth[0]), 100 + k);
    solved += r.reachable;
    if (!r.reachable) continue;
    EXPECT_LT((forwardKinematics(m, r.q).grasp.translation() - t.position_m).norm(), 1e-5);
    EXPECT_DOUBLE_EQ(r.q[0], truth[0]);  // the torso is not moved
    expectWithinLimits(m, r.q);
  }
  EXPECT_EQ(solved, 40);
}

TEST(ArmIk, FullOrientationRoundTrips) {
  const ArmModel m = tiagoSteelArm();
  Rng rng(7);
  int solved = 0;
  for (int k = 0; k < 20; ++k) {
    const JointVector truth = randomJoints(m, rng);
    const ArmFrames f = forwardKinematics(m, truth);
    const IkTarget t{f.grasp.translation(), approachAxis(f), fingerAxis(f)};
    const IkResult r = solveIk(m, t, armOut(truth[0]), 500 + k);
    solved += r.reachable;
    if (!r.reachable) continue;
    const ArmFrames g = forwardKinematics(m, r.q);
    EXPECT_LT((g.grasp.translation() - t.position_m).norm(), 1e-5);
    // Both axes fixed: the whole gripper orientation matches.
    EXPECT_LT((g.grasp.linear() - f.grasp.linear()).cwiseAbs().maxCoeff(), 1e-3);
    expectWithinLimits(m, r.q);
  }
  EXPECT_GE(solved, 19);
}

TEST(ArmIk, FarTargetIsUnreachable) {
  const ArmModel m = tiagoSteelArm();
  IkTarget t;
  t.position_m = Eigen::Vector3d(2.0, 0.0, 0.8);  // the arm spans well under 1.3 m
  IkOptions o;
  o.restarts = 5;
  const IkResult r = solveIk(m, t, armOut(0.35), 1, o);
  EXPECT_FALSE(r.reachable);
  EXPECT_EQ(r.attempts, 6);
  EXPECT_GT(r.position_error_m, 0.5);
  expectWithinLimits(m, r.q);
}

TEST(ArmIk, SameSeedSameAnswer) {
  const ArmModel m = tiagoSteelArm();
  IkTarget t;
  t.position_m = Eigen::Vector3d(0.5, 0.6, 0.9);
  t.approach = Eigen::Vector3d::UnitY();
  const IkResult a = solveIk(m, t, armOut(0.35), 42), b = solveIk(m, t, armOut(0.35), 42);
  ASSERT_TRUE(a.reachable);
  EXPECT_EQ(a.q, b.q);  // bit for bit
  EXPECT_EQ(a.iterations, b.iterations);
}

}  // namespace
}  // namespace ab
