// Collisions: driving into a wall starts exactly one contact, and the wall stops the base.
#include <gtest/gtest.h>

#include "sim/world/sim_world.hpp"
#include "tests/support/store_fixture.hpp"

namespace ab {
namespace {

TEST(SimContact, DrivingIntoAWallCountsOneCollision) {
  Scenario s = referenceStoreScenario();
  s.robot.noise_enabled = false;
  s.robot.start = {-13.0, 5.0, 3.14159265358979};  // facing the wall at x = -15 (face -14.75)
  SimWorld sim(s, fixtureSetup(s, 1));
  sim.command({5.0, 5.0});
  for (int i = 0; i < 500; ++i) sim.step();  // 8 s: would be ~3.6 m without the wall
  EXPECT_EQ(sim.collisions(), 1);
  const double x = sim.truth().pose.x_m;
  EXPECT_GT(x, -14.75 + s.robot.base.footprint_radius_m - 0.02);
  EXPECT_LT(x, -14.75 + s.robot.base.footprint_radius_m + 0.02);
  // Backing off and driving in again is a second collision.
  sim.command({-5.0, -5.0});
  for (int i = 0; i < 150; ++i) sim.step();
  sim.command({5.0, 5.0});
  for (int i = 0; i < 300; ++i) sim.step();
  EXPECT_EQ(sim.collisions(), 2);
}

TEST(SimContact, OpenSpaceHasNoCollisions) {
  Scenario s = referenceStoreScenario();
  s.robot.start = {-8.0, -2.0, 0.0};
  SimWorld sim(s, fixtureSetup(s, 1));
  sim.command({3.0, 3.5});
  for (int i = 0; i < 300; ++i) sim.step();
  EXPECT_EQ(sim.collisions(), 0);
}

}  // namespace
}  // namespace ab
