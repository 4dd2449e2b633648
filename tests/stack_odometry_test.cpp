// Tests for robot/stack/odometry: hand-computed straight, spin and arc motions, compass heading,
// odometry from commands and the measured wheel speeds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robot/stack/odometry.hpp"

namespace ab {
namespace {

constexpr double kR = 0.0985, kB = 0.4044;

OdometryParams nominal() {
  OdometryParams p;
  p.wheel_radius_m = kR;
  p.track_m = kB;
  return p;
}

TEST(Odometry, StraightLineFromEncoders) {
  Odometry odo(nominal());
  odo.reset({0.0, 1.0, 2.0}, {});
  // 10 steps of 32 ms, both wheels +0.5 rad each step: 10 * 0.5 * r forward.
  for (int k = 1; k <= 10; ++k) odo.update({0.032 * k, 1.0 + 0.5 * k, 2.0 + 0.5 * k}, {}, {});
  EXPECT_NEAR(odo.pose().x_m, 5.0 * kR, 1e-12);
  EXPECT_NEAR(odo.pose().y_m, 0.0, 1e-12);
  EXPECT_NEAR(odo.pose().yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(odo.measuredSpeeds().left_rad_s, 0.5 / 0.032, 1e-9);
}

TEST(Odometry, SpinOnTheSpot) {
  Odometry odo(nominal());
  odo.reset({}, {});
  // Right wheel forward, left back by the angle that makes a quarter turn: Δθ = 2 r a / b.
  const double a = (std::numbers::pi / 2) * kB / (2 * kR);
  odo.update({0.5, -a, a}, {}, {});
  EXPECT_NEAR(odo.pose().yaw_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(std::hypot(odo.pose().x_m, odo.pose().y_m), 0.0, 1e-12);
}

TEST(Odometry, ArcIsExactForConstantCurvatureInOneStep) {
  Odometry odo(nominal());
  odo.reset({}, {});
  // A quarter circle of radius R about (0, R): wheels travel (R ∓ b/2) π/2.
  const double radius = 1.0;
  const double left = (radius - kB / 2) * std::numbers::pi / 2 / kR;
  const double right = (radius + kB / 2) * std::numbers::pi / 2 / kR;
  odo.update({1.0, left, right}, {}, {});
  EXPECT_NEAR(odo.pose().x_m, radius, 1e-12);
  EXPECT_NEAR(odo.pose().y_m, radius, 1e-12);
  EXPECT_NEAR(odo.pose().yaw_rad, std::numbers::pi / 2, 1e-12);
}

TEST(Odometry, CompassHeadingReplacesEncoderHeading) {
  OdometryParams p = nominal();
  p.heading = HeadingSource::Compass;
  Odometry odo(p);
  odo.reset({}, {0.0, 0.3});  // the world yaw at reset becomes odometry yaw 0
  // Encoders say straight; the compass says the robot turned by 0.2 rad.
  odo.update({0.1, 1.0, 1.0}, {0.1, 0.5}, {});
  EXPECT_NEAR(odo.pose().yaw_rad, 0.2, 1e-12);
  const double d = kR;
  const double chord = d * std::sin(0.1) / 0.1;
  EXPECT_NEAR(odo.pose().x_m, chord * std::cos(0.1), 1e-12);
  EXPECT_NEAR(odo.pose().y_m, chord * std::sin(0.1), 1e-12);
}

TEST(Odometry, FromCommandsIgnoresTheEncoders) {
  OdometryParams p = nominal();
  p.source = OdometrySource::Commands;
  Odometry odo(p);
  odo.reset({}, {});
  odo.update({0.5, 0.0, 0.0}, {}, {4.0, 4.0});  // the wheels did not move; the command said 4 rad/s
  EXPECT_NEAR(odo.pose().x_m, 4.0 * 0.5 * kR, 1e-12);
}

TEST(Odometry, WheelGainsScaleEachWheel) {
  OdometryParams p = nominal();
  p.left_gain = 1.01;
  Odometry odo(p);
  odo.reset({}, {});
  odo.update({0.1, 1.0, 1.0}, {}, {});
  EXPECT_NEAR(odo.pose().yaw_rad, (kR - 1.01 * kR) / kB, 1e-12);
}

}  // namespace
}  // namespace ab
