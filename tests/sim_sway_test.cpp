// Torso sway: free oscillation at the natural frequency after a stop, and random forcing that
// moves the standing robot without turning its wheels.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/world/sim_world.hpp"
#include "tests/support/store_fixture.hpp"

namespace ab {
namespace {

Scenario swayScenario() {
  Scenario s = referenceStoreScenario();
  s.robot.start = {-8.0, -2.0, 0.0};
  s.robot.sway.enabled = true;
  return s;
}

TEST(SimSway, OscillatesAtItsNaturalFrequencyAfterAStop) {
  Scenario s = swayScenario();
  // Sway on without its random forcing: the oscillation after the stop is then free.
  // (robot.noise.enabled = false would switch sway off altogether.)
  s.robot.sway.forcing_std_n = 0.0;
  SimWorld sim(s, fixtureSetup(s, 3));
  sim.command({5.0, 5.0});
  for (int i = 0; i < 190; ++i) sim.step();  // ~3 s
  sim.command({0.0, 0.0});
  for (int i = 0; i < 100; ++i) sim.step();  // decelerate (~1 s) until the wheels stop
  ASSERT_LT(std::abs(sim.truth().wheel_left_rad_s), 1e-4);
  // Zero crossings of the fore-aft displacement over the next 5 s.
  std::vector<double> crossings;
  double prev = sim.truth().sway_x_m, prev_t = sim.time_s(), peak = 0.0;
  for (int i = 0; i < 312; ++i) {
    sim.step();
    const double x = sim.truth().sway_x_m, t = sim.time_s();
    peak = std::max(peak, std::abs(x));
    if ((prev < 0.0) != (x < 0.0)) crossings.push_back(prev_t + (t - prev_t) * prev / (prev - x));
    prev = x;
    prev_t = t;
  }
  ASSERT_GE(crossings.size(), 10u);
  EXPECT_GT(peak, 1e-3);  // a decelerating 15 kg torso on a 1.3 kN/m spring: mm, not microns
  const double period = 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double zeta = s.robot.sway.damping_ratio;
  const double f_damped = s.robot.sway.frequency_hz * std::sqrt(1.0 - zeta * zeta);
  EXPECT_NEAR(1.0 / period, f_damped, 0.02 * f_damped);
}

TEST(SimSway, RandomForcingMovesTheRobotNotTheWheels) {
  Scenario s = swayScenario();
  s.robot.noise_enabled = true;
  s.robot.sway.forcing_std_n = 20.0;
  SimWorld sim(s, fixtureSetup(s, 5));
  double max_sway = 0.0;
  for (int i = 0; i < 625; ++i) {  // 10 s standing still
    sim.step();
    max_sway = std::max(max_sway, std::hypot(sim.truth().sway_x_m, sim.truth().sway_y_m));
  }
  const TrueBaseState t = sim.truth();
  EXPECT_GT(max_sway, 1e-3);
  EXPECT_EQ(t.wheel_left_rad, 0.0);
  EXPECT_EQ(t.wheel_right_rad, 0.0);
  // The base creeps on its wheels under the torso's reaction: small but not zero.
  const double moved = std::hypot(t.pose.x_m - s.robot.start.x_m, t.pose.y_m - s.robot.start.y_m);
  EXPECT_GT(moved, 1e-7);
  EXPECT_LT(moved, 1e-2);
}

}  // namespace
}  // namespace ab
