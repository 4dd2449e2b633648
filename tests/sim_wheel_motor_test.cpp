// The wheel motors of the drive dynamics: a motor's acceleration share limits it while it speeds
// up, and braking reaches the whole limit (sim/scenario/robot_params.hpp, WheelLagParams).
#include <gtest/gtest.h>

#include "sim/world/drive_ode.hpp"

namespace ab {
namespace {

constexpr double kStep_s = 0.016;

// The built-in store's motors: the left one with six times the right's lag and a sixth of its
// acceleration while speeding up; no sway, so only the wheels move.
RobotParams weakLeftMotor() {
  RobotParams r;
  r.wheels.tau_left_s = 0.6;
  r.wheels.tau_right_s = 0.1;
  r.wheels.accel_share_left = 1.0 / 6.0;
  r.sway.enabled = false;
  return r;
}

void run(DriveOde& ode, double cmd_rad_s, double& t_s, double until_s) {
  DriveInputs in;
  in.cmd_left_rad_s = in.cmd_right_rad_s = cmd_rad_s;
  ode.setInputs(in, true);
  for (; t_s < until_s - 1e-9;) {
    t_s += kStep_s;
    ode.advance(t_s);
  }
}

TEST(SimWheelMotor, TheWeakMotorSpinsUpAtItsShareAndBrakesAtTheWholeLimit) {
  const RobotParams robot = weakLeftMotor();
  const double limit = robot.base.max_wheel_accel_rad_s2;
  DriveOde ode(robot, DriveOdeSettings{});
  double t_s = 0.0;
  // From rest towards 5 rad/s: the left wheel is held to a sixth of the limit for the first
  // second (its lag alone would allow 5 / 0.6 = 8.3 rad/s^2), the right to the whole limit
  // until its lag takes over near the command.
  run(ode, 5.0, t_s, 0.8);
  EXPECT_NEAR(ode.wheelSpeed(0), limit / 6.0 * t_s, 1e-3);
  EXPECT_NEAR(ode.wheelSpeed(1), limit * t_s, 1e-3);
  run(ode, 5.0, t_s, 8.0);
  EXPECT_NEAR(ode.wheelSpeed(0), 5.0, 0.05);
  // Braking from 5 rad/s to rest: the lag asks 5 / 0.6 = 8.3 rad/s^2, the motor gives the whole
  // limit, six times its spin-up rate.
  const double before = ode.wheelSpeed(0);
  const double t0_s = t_s;
  run(ode, 0.0, t_s, t0_s + 0.2);
  EXPECT_NEAR((before - ode.wheelSpeed(0)) / (t_s - t0_s), limit, 0.02);
  // Reversing: through zero at the braking rate, then spinning up the other way at its share.
  run(ode, -2.0, t_s, t_s + 2.0);  // about 1 s braking to rest, then 1 s the other way
  const double v0 = ode.wheelSpeed(0);
  ASSERT_LT(v0, 0.0);
  ASSERT_GT(v0, -2.0 + limit / 6.0 * 0.6);  // still accelerating at the share, not the lag
  const double t1_s = t_s;
  run(ode, -2.0, t_s, t1_s + 0.2);
  EXPECT_NEAR((v0 - ode.wheelSpeed(0)) / (t_s - t1_s), limit / 6.0, 0.01);
}

TEST(SimWheelMotor, AWholeShareIsTheOldSymmetricLimit) {
  RobotParams robot = weakLeftMotor();
  robot.wheels.accel_share_left = 1.0;
  const double limit = robot.base.max_wheel_accel_rad_s2;
  DriveOde ode(robot, DriveOdeSettings{});
  double t_s = 0.0;
  run(ode, 5.0, t_s, 0.4);  // the 0.6 s lag asks more than the limit: the limit holds
  EXPECT_NEAR(ode.wheelSpeed(0), limit * t_s, 1e-3);
}

}  // namespace
}  // namespace ab
