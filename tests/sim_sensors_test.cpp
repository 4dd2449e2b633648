// Sensors: encoders exact with noise off and quantised/noisy with it on, compass noise, and the
// lidar's schedule, geometry, range limits and body mask.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/world/sim_world.hpp"
#include "tests/support/store_fixture.hpp"

namespace ab {
namespace {

Scenario sensorScenario(bool noise) {
  Scenario s = referenceStoreScenario();
  s.robot.noise_enabled = noise;
  s.robot.start = {-8.0, -2.0, 0.0};
  return s;
}

void drive(SimWorld& sim, int steps) {
  sim.command({3.0, 3.3});
  for (int i = 0; i < steps; ++i) sim.step();
}

TEST(SimSensors, EncodersAreExactWithNoiseOff) {
  Scenario s = sensorScenario(false);
  s.robot.encoders.noise_std_rad = 0.01;  // ignored: the master switch is off
  SimWorld sim(s, fixtureSetup(s, 1));
  drive(sim, 100);
  const EncoderReading e = sim.encoders();
  EXPECT_EQ(e.left_rad, sim.truth().wheel_left_rad);
  EXPECT_EQ(e.right_rad, sim.truth().wheel_right_rad);
  EXPECT_EQ(e.t_s, sim.time_s());
  EXPECT_EQ(sim.compass().yaw_rad, sim.truth().pose.yaw_rad);
}

TEST(SimSensors, EncodersAreQuantisedWithNoiseOn) {
  Scenario s = sensorScenario(true);
  s.robot.encoders.noise_std_rad = 0.0;
  SimWorld sim(s, fixtureSetup(s, 1));
  drive(sim, 100);
  const double tick = 2.0 * std::numbers::pi / s.robot.encoders.ticks_per_rev;
  const EncoderReading e = sim.encoders();
  const double ticks = e.left_rad / tick;
  EXPECT_NEAR(ticks, std::round(ticks), 1e-6);
  EXPECT_LE(std::abs(e.left_rad - sim.truth().wheel_left_rad), 0.5 * tick + 1e-12);
  EXPECT_NE(e.left_rad, sim.truth().wheel_left_rad);
}

TEST(SimSensors, EncoderAndCompassNoiseHaveTheirStandardDeviation) {
  Scenario s = sensorScenario(true);
  s.robot.encoders.noise_std_rad = 0.01;
  s.robot.compass.noise_std_rad = 0.02;
  SimWorld sim(s, fixtureSetup(s, 9));
  const double truth_yaw = sim.truth().pose.yaw_rad;
  double se = 0.0, sc = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double e = sim.encoders().left_rad;  // at rest: true angle 0, quantised to 0
    const double c = sim.compass().yaw_rad - truth_yaw;
    se += e * e;
    sc += c * c;
  }
  EXPECT_NEAR(std::sqrt(se / n), 0.01, 0.001);
  EXPECT_NEAR(std::sqrt(sc / n), 0.02, 0.002);
}

TEST(SimSensors, LidarSweepsAtItsRateAndSeesTheWall) {
  Scenario s = sensorScenario(false);
  s.robot.start = {-12.0, 5.0, std::numbers::pi};  // facing the wall at x = -15 (face at -14.75)
  SimWorld sim(s, fixtureSetup(s, 1));
  const LidarScan* scan = sim.lidar();
  ASSERT_NE(scan, nullptr);
  EXPECT_EQ(sim.lidar(), nullptr);  // no new sweep until 0.1 s later
  ASSERT_EQ(scan->ranges_m.size(), 667u);
  EXPECT_DOUBLE_EQ(scan->angle_min_rad, -s.robot.lidar.fov_rad / 2);
  // The middle ray looks straight ahead: the wall face is 14.75 - 12 - 0.202 m from the sensor.
  EXPECT_NEAR(scan->ranges_m[333], 2.75 - s.robot.lidar.mount_x_m, 1e-5);
  // A ray 30 degrees off axis sees the same wall further away.
  const int i30 =
      333 + static_cast<int>(std::lround((std::numbers::pi / 6) / scan->angle_increment_rad));
  const double a = scan->angle_min_rad + i30 * scan->angle_increment_rad;
  EXPECT_NEAR(scan->ranges_m[i30], (2.75 - s.robot.lidar.mount_x_m) / std::cos(a), 1e-5);
  // Rays towards -y see nothing within 5.6 m (the table is further south): they read +inf.
  int misses = 0;
  for (double r : scan->ranges_m) misses += std::isinf(r) ? 1 : 0;
  EXPECT_GT(misses, 0);
  for (int i = 0; i < 6; ++i) sim.step();  // 0.096 s
  EXPECT_EQ(sim.lidar(), nullptr);
  sim.step();  // 0.112 s
  const LidarScan* next = sim.lidar();
  ASSERT_NE(next, nullptr);
  EXPECT_DOUBLE_EQ(next->t_s, sim.time_s());
}

TEST(SimSensors, LidarMaskNoiseAndLimits) {
  Scenario s = sensorScenario(true);
  s.robot.start = {-12.0, 5.0, std::numbers::pi};
  s.robot.lidar.body_mask = true;
  s.robot.lidar.range_max_m = 2.0;  // the wall at ~2.55 m is out of range now
  SimWorld sim(s, fixtureSetup(s, 1));
  const LidarScan* scan = sim.lidar();
  ASSERT_NE(scan, nullptr);
  for (int i = 0; i < 83; ++i) EXPECT_TRUE(std::isinf(scan->ranges_m[i]));
  for (int i = 584; i < 667; ++i) EXPECT_TRUE(std::isinf(scan->ranges_m[i]));
  EXPECT_TRUE(std::isinf(scan->ranges_m[333]));

  Scenario n = sensorScenario(true);
  n.robot.start = {-12.0, 5.0, std::numbers::pi};
  n.robot.lidar.noise_std_m = 0.01;
  SimWorld noisy(n, fixtureSetup(n, 1));
  const double r = noisy.lidar()->ranges_m[333];
  EXPECT_NE(r, 2.75 - n.robot.lidar.mount_x_m);
  EXPECT_NEAR(r, 2.75 - n.robot.lidar.mount_x_m, 0.06);
}

}  // namespace
}  // namespace ab
