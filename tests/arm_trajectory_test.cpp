// Timed joint motion: durations follow the URDF velocity limits and the documented acceleration,
// joints stay synchronised and within their limits, and the profile ends exactly at the target.
#include "robot/arm/arm_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ab {
namespace {

constexpr double kAccelTime = 0.5;

TEST(ArmTrajectory, TrapezoidTakesDistanceOverSpeedPlusRampTime) {
  const ArmModel m = tiagoSteelArm();
  const JointVector a = accelerationLimits(m, kAccelTime);
  JointVector q0 = JointVector::Zero(), q1 = q0;
  q1[1] = 3.0;  // arm_1 at 1.95 rad/s: d/v + v/a = 3/1.95 + 0.5
  EXPECT_NEAR(ArmTrajectory(q0, q1, m.velocity(), a).duration_s(), 3.0 / 1.95 + 0.5, 1e-12);
  JointVector t1 = JointVector::Zero();
  t1[0] = 0.35;  // the full torso lift at 0.07 m/s: 5 s + 0.5 s
  EXPECT_NEAR(ArmTrajectory(q0, t1, m.velocity(), a).duration_s(), 5.5, 1e-12);
}

TEST(ArmTrajectory, ShortMoveIsATriangle) {
  const ArmModel m = tiagoSteelArm();
  const JointVector a = accelerationLimits(m, kAccelTime);
  JointVector q0 = JointVector::Zero(), q1 = q0;
  q1[7] = 0.1;  // arm_7: a = 1.76/0.5 = 3.52 rad/s², T = 2 sqrt(d/a)
  const ArmTrajectory tr(q0, q1, m.velocity(), a);
  EXPECT_NEAR(tr.duration_s(), 2.0 * std::sqrt(0.1 / 3.52), 1e-12);
  EXPECT_NEAR(tr.sample(0.5 * tr.duration_s())[7], 0.05, 1e-12);  // symmetric
}

TEST(ArmTrajectory, SynchronisedWithinLimitsAndExactAtTheEnd) {
  const ArmModel m = tiagoSteelArm();
  const JointVector a = accelerationLimits(m, kAccelTime);
  JointVector q0, q1;
  q0 << 0.35, 1.3, -0.2, 0, -0.2, 0, 0, 0;             // arm_out
  q1 << 0.35, 2.68, 0.3, -1, -0.32, -2.07, 1.2, 2.07;  // grab_high
  const ArmTrajectory tr(q0, q1, m.velocity(), a);
  // arm_5 (2.07 rad at 1.95 rad/s) and arm_7 (2.07 at 1.76) limit; arm_7 is the slowest.
  EXPECT_NEAR(tr.duration_s(), 2.07 / 1.76 + kAccelTime, 1e-12);
  const JointVector v = m.velocity();
  for (double t = 0.0; t <= tr.duration_s(); t += 0.01) {
    const JointVector qd = tr.velocity(t);
    for (int i = 0; i < kArmJointCount; ++i) EXPECT_LE(std::abs(qd[i]), v[i] * (1 + 1e-12));
    // Every joint is the same fraction of the way.
    const JointVector q = tr.sample(t);
    const double s = (q[7] - q0[7]) / (q1[7] - q0[7]);
    for (int i = 1; i < kArmJointCount; ++i)
      if (q1[i] != q0[i]) {
        EXPECT_NEAR((q[i] - q0[i]) / (q1[i] - q0[i]), s, 1e-12);
      }
  }
  EXPECT_EQ(tr.sample(tr.duration_s()), q1);
  EXPECT_EQ(tr.sample(-1.0), q0);
}

TEST(ArmTrajectory, NoMotionTakesNoTime) {
  const ArmModel m = tiagoSteelArm();
  const JointVector q = JointVector::Constant(0.2);
  EXPECT_EQ(ArmTrajectory(q, q, m.velocity(), accelerationLimits(m, kAccelTime)).duration_s(), 0.0);
}

}  // namespace
}  // namespace ab
