// Roll-moment load transfer between the drive wheels and the rolling radius it gives each wheel:
// the moment's terms and signs, lift-off, and in the simulator the odometry error it makes on a
// curve, larger with the torso lifted and absent with rigid wheels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/world/load_transfer.hpp"
#include "sim/world/sim_world.hpp"
#include "tests/support/store_fixture.hpp"

namespace ab {
namespace {

LoadTransferInput baseOnly(double accel_y_m_s2) {
  LoadTransferInput in;
  in.track_m = 0.4;
  in.static_load_n = 200.0;
  in.base_mass_kg = 60.0;
  in.base_com_height_m = 0.15;
  in.base_accel_y_m_s2 = accel_y_m_s2;
  return in;
}

TEST(LoadTransfer, TurningLoadsTheOuterWheel) {
  // Accelerating to the left (a left turn's centripetal acceleration): the right wheel, on the
  // outside, takes m a h / track more; the total stays.
  const WheelLoads l = wheelLoads(baseOnly(0.5));
  EXPECT_NEAR(l.right_n - 200.0, 60.0 * 0.5 * 0.15 / 0.4, 1e-12);
  EXPECT_NEAR(l.left_n + l.right_n, 400.0, 1e-12);
  const WheelLoads r = wheelLoads(baseOnly(-0.5));
  EXPECT_NEAR(r.left_n, l.right_n, 1e-12);
}

TEST(LoadTransfer, TheTorsoLoadsTheSideItLeansToAndPullsOverThroughItsHeight) {
  LoadTransferInput in = baseOnly(0.0);
  in.torso_mass_kg = 15.0;
  in.torso_com_height_m = 1.2;
  in.torso_offset_y_m = 0.004;  // leaning left
  const WheelLoads lean = wheelLoads(in);
  EXPECT_NEAR(lean.left_n - 200.0, 15.0 * 9.81 * 0.004 / 0.4, 1e-12);
  in.torso_offset_y_m = 0.0;
  in.torso_force_on_base_y_n = 3.0;  // the torso pulls the base to the left at its height
  const WheelLoads pull = wheelLoads(in);
  EXPECT_NEAR(pull.left_n - 200.0, 3.0 * 1.2 / 0.4, 1e-12);
  // The same pull from higher up moves more load.
  in.torso_com_height_m = 0.85;
  EXPECT_LT(wheelLoads(in).left_n, pull.left_n);
}

TEST(LoadTransfer, AWheelLiftsOffRatherThanPull) {
  const WheelLoads l = wheelLoads(baseOnly(50.0));
  EXPECT_EQ(l.left_n, 0.0);
  EXPECT_EQ(l.right_n, 400.0);
}

TEST(LoadTransfer, ALoadedWheelRollsSmaller) {
  EXPECT_EQ(rollingRadius_m(0.0985, 250.0, 200.0, 0.0), 0.0985);  // rigid
  EXPECT_NEAR(rollingRadius_m(0.0985, 250.0, 200.0, 1e5), 0.0985 - 5e-4, 1e-15);
  EXPECT_NEAR(rollingRadius_m(0.0985, 150.0, 200.0, 1e5), 0.0985 + 5e-4, 1e-15);
}

// Drives a 1 m left circle on open floor for 40 s (sway on, its random forcing off, so the
// only load changes are the turn's and the torso's lean) and returns the heading the wheel
// angles give minus the true heading.
double encoderHeadingError_rad(double lift_m, double stiffness_n_per_m) {
  Scenario s = referenceStoreScenario();
  s.robot.start = {-9.0, 0.0, 0.0};
  s.robot.noise_enabled = true;
  s.robot.sway.enabled = true;
  s.robot.sway.forcing_std_n = 0.0;
  s.robot.base.rolling_radius_stiffness_n_per_m = stiffness_n_per_m;
  s.arm.torso_m = lift_m;
  SimWorld sim(s, fixtureSetup(s, 7));
  sim.command({4.0, 6.0});
  for (int i = 0; i < 2500; ++i) sim.step();
  const TrueBaseState t = sim.truth();
  const double r = s.robot.base.wheel_radius_m, track = s.robot.base.track_m;
  const double encoder_yaw = r * (t.wheel_right_rad - t.wheel_left_rad) / track;
  const double true_yaw = t.pose.yaw_rad + 2.0 * std::numbers::pi * std::round(
      (encoder_yaw - t.pose.yaw_rad) / (2.0 * std::numbers::pi));
  return encoder_yaw - true_yaw;
}

TEST(LoadTransfer, OnACurveTheOuterWheelsLoadTurnsTheBaseLessThanItsEncodersSay) {
  const double rigid = encoderHeadingError_rad(0.35, 0.0);
  const double low = encoderHeadingError_rad(0.0, 1e5) - rigid;
  const double lifted = encoderHeadingError_rad(0.35, 1e5) - rigid;
  std::printf("heading error: rigid %.6f, load transfer at lift 0 %+.6f, at 0.35 m %+.6f rad\n",
              rigid, low, lifted);
  // Rigid wheels: only the creep's slip separates the two (the torso's offset behind the axle
  // needs a yaw moment in the turn).
  EXPECT_LT(std::abs(rigid), 0.01);
  // The loaded outer (right) wheel rolls less far than it turns: the base turns less.
  EXPECT_GT(low, 0.01);
  // The lifted torso acts higher up and moves more load. In the steady turn the base's
  // centripetal acceleration a loads the outer wheel by a (m_b h_b + m_t h_t + m_t^2 g / k) / track
  // (the last term: the torso leaning out by m_t a / k), so the error grows in that ratio.
  const Scenario s = referenceStoreScenario();
  const RobotParams& r = s.robot;
  const double k = r.sway.mass_kg * std::pow(2.0 * std::numbers::pi * r.sway.frequency_hz, 2);
  const double lean = r.sway.mass_kg * r.sway.mass_kg * 9.81 / k;
  const double base = r.base.mass_kg * r.base.com_height_m;
  const double ratio = (base + r.sway.mass_kg * (r.sway.com_height_m + 0.35) + lean) /
                       (base + r.sway.mass_kg * r.sway.com_height_m + lean);
  EXPECT_NEAR(lifted / low, ratio, 0.03 * ratio);
}

}  // namespace
}  // namespace ab
