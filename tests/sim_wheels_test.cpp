// Wheel motors and traction: step response of the lag + acceleration limit, the heading turn
// from unequal lags, straight-line consistency of wheels and pose, and slip on low friction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/world/sim_world.hpp"
#include "tests/support/store_fixture.hpp"

namespace ab {
namespace {

// The store, noise off, nominal kinematics; the robot in the open space west of the shelves.
Scenario quietScenario() {
  Scenario s = referenceStoreScenario();
  s.robot.noise_enabled = false;
  s.robot.start = {-8.0, -2.0, 0.0};
  return s;
}

// The analytic model: omega' = clamp((cmd - omega) / tau, +-a_max) from rest, cmd > tau*a_max.
double stepResponse(double cmd, double tau, double a_max, double t) {
  const double t1 = (cmd - tau * a_max) / a_max;  // end of the acceleration-limited ramp
  if (t <= t1) return a_max * t;
  return cmd - tau * a_max * std::exp(-(t - t1) / tau);
}

TEST(SimWheels, StepResponseMatchesLagAndAccelerationLimit) {
  Scenario s = quietScenario();
  s.robot.sway.enabled = false;
  s.robot.wheels.tau_left_s = 0.3;
  s.robot.wheels.tau_right_s = 0.05;
  SimWorld sim(s, fixtureSetup(s, 1));
  const double cmd = 5.0, a_max = s.robot.base.max_wheel_accel_rad_s2;
  sim.command({cmd, cmd});
  double worst = 0.0;
  for (int i = 0; i < 250; ++i) {  // 4 s
    sim.step();
    const TrueBaseState t = sim.truth();
    const double tl = sim.time_s();
    worst = std::max(worst, std::abs(t.wheel_left_rad_s - stepResponse(cmd, 0.3, a_max, tl)));
    worst = std::max(worst, std::abs(t.wheel_right_rad_s - stepResponse(cmd, 0.05, a_max, tl)));
  }
  EXPECT_LT(worst, 1e-3);  // CVODE at rtol 1e-5: 0.02 % of the command
  // Command above the maximum speed: saturates at the maximum.
  sim.command({100.0, 100.0});
  for (int i = 0; i < 300; ++i) sim.step();
  EXPECT_NEAR(sim.truth().wheel_right_rad_s, s.robot.base.max_wheel_speed_rad_s, 1e-6);
}

double headingAfterEqualCommands(double tau_left, double tau_right) {
  Scenario s = quietScenario();
  s.robot.wheels.tau_left_s = tau_left;
  s.robot.wheels.tau_right_s = tau_right;
  SimWorld sim(s, fixtureSetup(s, 1));
  sim.command({5.0, 5.0});
  for (int i = 0; i < 125; ++i) sim.step();  // 2 s
  return sim.truth().pose.yaw_rad;
}

TEST(SimWheels, UnequalLagsTurnTheRobot) {
  const double equal = headingAfterEqualCommands(0.05, 0.05);
  const double unequal = headingAfterEqualCommands(0.3, 0.05);
  EXPECT_LT(std::abs(equal), 1e-6);
  // The slow left wheel lags: the robot turns left (positive yaw), by several degrees.
  EXPECT_GT(unequal, 0.05);
}

void checkStraightDrive(bool sway, double rolling_tolerance_m) {
  Scenario s = quietScenario();  // noise off: no random sway forcing either
  s.robot.sway.enabled = sway;
  SimWorld sim(s, fixtureSetup(s, 1));
  const double omega = 5.0, r = s.robot.base.wheel_radius_m;
  sim.command({omega, omega});
  for (int i = 0; i < 125; ++i) sim.step();  // settle: 2 s
  const TrueBaseState a = sim.truth();
  for (int i = 0; i < 625; ++i) sim.step();  // 10 s at constant speed
  const TrueBaseState b = sim.truth();
  EXPECT_NEAR(b.wheel_left_rad_s, omega, 1e-4);  // integrator tolerance
  const double distance = b.pose.x_m - a.pose.x_m;
  EXPECT_NEAR(distance, omega * r * 10.0, 1e-3);
  EXPECT_NEAR(distance, r * (b.wheel_left_rad - a.wheel_left_rad), rolling_tolerance_m);
  EXPECT_LT(std::abs(b.pose.y_m - s.robot.start.y_m), 1e-9);
  EXPECT_LT(std::abs(b.pose.yaw_rad), 1e-9);
  EXPECT_LT(std::abs(b.slip_left_m_s), 1e-4);
  EXPECT_EQ(sim.collisions(), 0);
}

TEST(SimWheels, StraightDriveRollsExactlyAsFarAsTheWheelsTurn) {
  // Without sway nothing but the wheels moves the body: equal to rounding.
  checkStraightDrive(false, 1e-7);
}

TEST(SimWheels, StraightDriveWithSwayStaysOnTheLine) {
  // The decaying fore-aft sway after the start creeps the base a few microns against its
  // wheels (the reference project's "changes the trajectory without impacting the wheel speed").
  checkStraightDrive(true, 1e-4);
}

double maxSlip(double mu, double accel_rad_s2) {
  Scenario s = quietScenario();
  s.robot.sway.enabled = false;
  s.robot.base.friction_mu = mu;
  s.robot.base.max_wheel_accel_rad_s2 = accel_rad_s2;
  s.robot.wheels.tau_left_s = s.robot.wheels.tau_right_s = 0.01;
  SimWorld sim(s, fixtureSetup(s, 1));
  sim.command({6.0, 6.0});
  double worst = 0.0;
  for (int i = 0; i < 60; ++i) {
    sim.step();
    worst = std::max(
        {worst, std::abs(sim.truth().slip_left_m_s), std::abs(sim.truth().slip_right_m_s)});
  }
  return worst;
}

TEST(SimWheels, WheelsSlipOnlyWhenTractionRunsOut) {
  // 40 rad/s^2 asks ~4 m/s^2 of the base: ~240 N, against mu*N = 0.05*2*184 N on a slick floor.
  EXPECT_GT(maxSlip(0.05, 40.0), 0.2);
  EXPECT_LT(maxSlip(1.0, 40.0), 0.02);  // creep only: F / C ~ 6 mm/s
}

TEST(SimWheels, PlaceRobotStopsEverythingAndEncodersContinue) {
  Scenario s = quietScenario();
  SimWorld sim(s, fixtureSetup(s, 1));
  sim.command({4.0, 3.0});
  for (int i = 0; i < 100; ++i) sim.step();
  const TrueBaseState before = sim.truth();
  sim.placeRobot({-10.0, 2.0, 1.0});
  const TrueBaseState t = sim.truth();
  EXPECT_NEAR(t.pose.x_m, -10.0, 1e-6);
  EXPECT_NEAR(t.pose.y_m, 2.0, 1e-6);
  EXPECT_NEAR(t.pose.yaw_rad, 1.0, 1e-6);
  EXPECT_EQ(t.vx_m_s, 0.0);
  EXPECT_EQ(t.yaw_rate_rad_s, 0.0);
  EXPECT_EQ(t.wheel_left_rad_s, 0.0);
  EXPECT_EQ(t.sway_x_m, 0.0);
  EXPECT_EQ(t.wheel_left_rad, before.wheel_left_rad);
  for (int i = 0; i < 50; ++i) sim.step();  // stays put until commanded
  EXPECT_NEAR(sim.truth().pose.x_m, -10.0, 1e-6);
  EXPECT_EQ(sim.truth().wheel_left_rad, before.wheel_left_rad);
}

}  // namespace
}  // namespace ab
