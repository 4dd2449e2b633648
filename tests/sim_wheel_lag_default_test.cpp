// The built-in store's wheels reproduce the reference project's lag by default: from rest, with
// equal commands, one wheel takes 5-7 times as long as the other to reach the commanded speed
// ("nearly six times as long ... even as both started from 0"), at the controllers' 2 rad/s turn
// speed, their 5 rad/s drive speed and the motors' top speed, measured as the robot would
// measure it: from the simulated wheel encoders at the control step.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/load.hpp"
#include "sim/world/sim_world.hpp"

namespace ab {
namespace {

struct ReachTimes {
  double left_s = -1.0, right_s = -1.0;  // -1: never reached
};

// Time after a step command of `cmd` on both wheels until each wheel's encoder speed first comes
// within 5 % of it.
ReachTimes reachTimes(std::uint64_t seed, double cmd) {
  Scenario s = loadScenario("").configs.at(0);
  // Open floor west of the shelves, facing +y: 13 m to the north wall, nothing to hit.
  s.robot.start = {-9.0, -6.0, 1.5707963267948966};
  SimWorld sim(s, drawEpisodeSetup(s, seed));
  const int physics_per_control =
      static_cast<int>(std::lround(s.sim.control_step_s / s.sim.physics_step_s));
  EncoderReading last = sim.encoders();
  sim.command({cmd, cmd});
  ReachTimes t;
  const double t0 = sim.time_s();
  while (sim.time_s() - t0 < 15.0 && (t.left_s < 0.0 || t.right_s < 0.0)) {
    for (int i = 0; i < physics_per_control; ++i) sim.step();
    const EncoderReading e = sim.encoders();
    const double dt = e.t_s - last.t_s;
    const double left = (e.left_rad - last.left_rad) / dt,
                 right = (e.right_rad - last.right_rad) / dt;
    if (t.left_s < 0.0 && left >= 0.95 * cmd) t.left_s = e.t_s - t0;
    if (t.right_s < 0.0 && right >= 0.95 * cmd) t.right_s = e.t_s - t0;
    last = e;
  }
  return t;
}

double ratio(const ReachTimes& t) {
  return std::max(t.left_s, t.right_s) / std::min(t.left_s, t.right_s);
}

TEST(SimWheelLagDefault, OneWheelTakesFiveToSevenTimesAsLongFromRestAtEverySpeed) {
  const Scenario s = loadScenario("").configs.at(0);
  const double speeds_rad_s[] = {s.control.turn_speed_rad_s, s.control.drive_speed_rad_s,
                                 s.robot.base.max_wheel_speed_rad_s};
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    for (const double cmd : speeds_rad_s) {
      const ReachTimes t = reachTimes(seed, cmd);
      ASSERT_GT(t.left_s, 0.0) << "the left wheel never reached " << cmd << " rad/s";
      ASSERT_GT(t.right_s, 0.0) << "the right wheel never reached " << cmd << " rad/s";
      std::printf("seed %d, %.2f rad/s: left %.3f s, right %.3f s, ratio %.2f\n",
                  static_cast<int>(seed), cmd, t.left_s, t.right_s, ratio(t));
      EXPECT_GT(t.left_s, t.right_s);  // the left wheel is the slow one
      EXPECT_GE(ratio(t), 5.0) << cmd << " rad/s";
      EXPECT_LE(ratio(t), 7.0) << cmd << " rad/s";
    }
  }
}

}  // namespace
}  // namespace ab
