// Determinism: two simulators with the same scenario, seed and commands give bit-identical
// truth and readings; a different seed gives different noise.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "sim/world/sim_world.hpp"
#include "tests/support/store_fixture.hpp"

namespace ab {
namespace {

// Every double of an episode's truth and readings, in order.
std::vector<double> record(std::uint64_t seed) {
  Scenario s = referenceStoreScenario();
  s.robot.start = {-8.0, -2.0, 0.0};
  s.robot.encoders.noise_std_rad = 1e-3;
  s.robot.wheels.tau_left_s = 0.3;
  SimWorld sim(s, fixtureSetup(s, seed));
  std::vector<double> out;
  for (int i = 0; i < 1500; ++i) {
    if (i % 2 == 0) {
      const double k = 0.001 * (i % 400);
      sim.command({2.0 + k, 3.0 - k});
      const EncoderReading e = sim.encoders();
      out.insert(out.end(), {e.left_rad, e.right_rad, sim.compass().yaw_rad});
    }
    if (const LidarScan* scan = sim.lidar())
      out.insert(out.end(), scan->ranges_m.begin(), scan->ranges_m.end());
    sim.step();
    const TrueBaseState t = sim.truth();
    out.insert(out.end(),
               {t.pose.x_m, t.pose.y_m, t.pose.yaw_rad, t.vx_m_s, t.vy_m_s, t.yaw_rate_rad_s,
                t.wheel_left_rad_s, t.wheel_right_rad_s, t.wheel_left_rad, t.wheel_right_rad,
                t.sway_x_m, t.sway_y_m, t.slip_left_m_s, t.slip_right_m_s});
  }
  out.push_back(sim.collisions());
  return out;
}

TEST(SimDeterminism, SameSeedGivesBitIdenticalResults) {
  const std::vector<double> a = record(42), b = record(42);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(SimDeterminism, DifferentSeedsGiveDifferentNoise) {
  const std::vector<double> a = record(42), b = record(43);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NE(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace ab
