// Seeded randomisation (parameter draws, start jitter, block layout) and the scenario digest.
#include <gtest/gtest.h>

#include <set>

#include "sim/scenario/load.hpp"

namespace ab {
namespace {

const char* kRanged =
    "robot:\n"
    "  wheels:\n"
    "    tau_left_s: {uniform: [0.1, 0.5]}\n"
    "    tau_right_s: 0.05\n"
    "  base: {wheel_diameter_ratio: {uniform: [0.998, 1.002]}}\n"
    "  sensors: {encoders: {ticks_per_rev: {uniform: [1000, 1003]}}}\n";

TEST(ScenarioRandom, RangesGiveDrawsInFileOrderAndMidpoints) {
  const Scenario s = loadScenarioText(kRanged, "t.yaml").configs[0];
  ASSERT_EQ(s.randomize.params.size(), 3u);
  EXPECT_EQ(s.randomize.params[0].key, "robot.wheels.tau_left_s");
  EXPECT_EQ(s.randomize.params[1].key, "robot.base.wheel_diameter_ratio");
  EXPECT_EQ(s.randomize.params[2].key, "robot.sensors.encoders.ticks_per_rev");
  EXPECT_DOUBLE_EQ(s.robot.wheels.tau_left_s, 0.3);
  EXPECT_DOUBLE_EQ(s.robot.base.wheel_diameter_ratio, 1.0);
  EXPECT_EQ(s.robot.encoders.ticks_per_rev, 1001);
}

TEST(ScenarioRandom, DrawsAreDeterministicInRangeAndDifferBySeed) {
  const Scenario s = loadScenarioText(kRanged, "t.yaml").configs[0];
  std::set<double> taus;
  std::set<int> ticks;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const EpisodeSetup a = drawEpisodeSetup(s, seed);
    const EpisodeSetup b = drawEpisodeSetup(s, seed);
    EXPECT_EQ(a.seed, seed);
    EXPECT_EQ(a.robot.wheels.tau_left_s, b.robot.wheels.tau_left_s);
    EXPECT_EQ(a.robot.base.wheel_diameter_ratio, b.robot.base.wheel_diameter_ratio);
    EXPECT_GE(a.robot.wheels.tau_left_s, 0.1);
    EXPECT_LT(a.robot.wheels.tau_left_s, 0.5);
    EXPECT_GE(a.robot.base.wheel_diameter_ratio, 0.998);
    EXPECT_LE(a.robot.base.wheel_diameter_ratio, 1.002);
    EXPECT_GE(a.robot.encoders.ticks_per_rev, 1000);
    EXPECT_LE(a.robot.encoders.ticks_per_rev, 1003);
    EXPECT_EQ(a.robot.wheels.tau_right_s, 0.05);  // not drawn
    EXPECT_EQ(a.blocks.size(), s.world.blocks.size());
    taus.insert(a.robot.wheels.tau_left_s);
    ticks.insert(a.robot.encoders.ticks_per_rev);
  }
  EXPECT_GT(taus.size(), 190u);
  EXPECT_EQ(ticks.size(), 4u);  // every whole value in [1000, 1003] occurs
}

TEST(ScenarioRandom, NothingRandomByDefault) {
  const Scenario s = loadScenario("").configs[0];
  const EpisodeSetup e = drawEpisodeSetup(s, 12345);
  EXPECT_EQ(e.robot.start.x_m, s.robot.start.x_m);
  EXPECT_EQ(e.robot.wheels.tau_left_s, s.robot.wheels.tau_left_s);
  ASSERT_EQ(e.blocks.size(), s.world.blocks.size());
  for (std::size_t i = 0; i < e.blocks.size(); ++i) {
    EXPECT_EQ(e.blocks[i].center_m, s.world.blocks[i].center_m);
  }
}

TEST(ScenarioRandom, StartJitterStaysInItsBox) {
  LoadOptions o;
  o.overrides = {parseOverride("randomize={start_xy_m: 0.2, start_yaw_rad: 0.1}")};
  const Scenario s = loadScenario("", o).configs[0];
  bool moved = false;
  for (std::uint64_t seed = 1; seed < 50; ++seed) {
    const Pose2 p = drawEpisodeSetup(s, seed).robot.start;
    EXPECT_LE(std::abs(p.x_m + 5.0), 0.2);
    EXPECT_LE(std::abs(p.y_m), 0.2);
    EXPECT_LE(std::abs(p.yaw_rad), 0.1);
    moved = moved || p.x_m != -5.0;
    EXPECT_EQ(drawEpisodeSetup(s, seed).robot.start.x_m, p.x_m);
  }
  EXPECT_TRUE(moved);
}

TEST(ScenarioRandom, BlockLayoutUsesDistinctShelfSlots) {
  LoadOptions o;
  o.overrides = {parseOverride("randomize.blocks=true"), parseOverride("randomize.block_count=20")};
  const Scenario s = loadScenario("", o).configs[0];
  const EpisodeSetup a = drawEpisodeSetup(s, 7);
  const EpisodeSetup b = drawEpisodeSetup(s, 8);
  ASSERT_EQ(a.blocks.size(), 20u);
  std::set<Vec3> distinct;
  for (const Block& blk : a.blocks) {
    distinct.insert(blk.center_m);
    bool on_slot = false;
    for (const ShelfUnit& u : s.world.shelves) {
      const bool inside = std::abs(blk.center_m[0] - u.center_m[0]) < 0.5 * u.size_m[0] &&
                          std::abs(blk.center_m[1] - u.center_m[1]) < 0.5 * u.size_m[1];
      // Front half: the block is on the side of the centre line the unit faces.
      const bool front = (blk.center_m[1] - u.center_m[1]) * std::sin(u.front_yaw_rad) > 0.0;
      for (double h : u.board_heights_m) {
        on_slot = on_slot || (inside && front && std::abs(blk.center_m[2] - h - 0.035) < 1e-12);
      }
    }
    EXPECT_TRUE(on_slot);
    for (const Item& it : s.world.items) {  // never inside a distractor
      bool apart = false;
      for (int k = 0; k < 3; ++k) {
        apart = apart ||
                std::abs(it.center_m[k] - blk.center_m[k]) >= 0.5 * (it.size_m[k] + blk.size_m);
      }
      EXPECT_TRUE(apart);
    }
  }
  EXPECT_EQ(distinct.size(), 20u);
  bool differ = false;
  for (std::size_t i = 0; i < 20; ++i)
    differ = differ || a.blocks[i].center_m != b.blocks[i].center_m;
  EXPECT_TRUE(differ);
  const EpisodeSetup a2 = drawEpisodeSetup(s, 7);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(a.blocks[i].center_m, a2.blocks[i].center_m);
}

TEST(ScenarioDigest, SameTaskSameDigest) {
  const std::string base = loadScenario("").digest;
  EXPECT_EQ(base.size(), 16u);
  for (const char* robot_or_stack :
       {"control.velocity_matching=true", "control.controller=pure_pursuit",
        "odometry.source=commands", "robot.wheels.tau_left_s=0.2", "robot.noise.enabled=false"}) {
    LoadOptions o;
    o.overrides = {parseOverride(robot_or_stack)};
    EXPECT_EQ(loadScenario("", o).digest, base) << robot_or_stack;
  }
  LoadOptions n;
  n.episodes = 100;
  EXPECT_EQ(loadScenario("", n).digest, base);
}

TEST(ScenarioDigest, DifferentTaskDifferentDigest) {
  const std::string base = loadScenario("").digest;
  for (const char* task :
       {"world.floor.size_m=[30, 16.2]", "sim.physics_step_s=0.008", "mission.strategy=square",
        "seed=2", "score.rpe_start_stride=5", "randomize.blocks=true"}) {
    LoadOptions o;
    o.overrides = {parseOverride(task)};
    EXPECT_NE(loadScenario("", o).digest, base) << task;
  }
  const std::string moved_block =
      std::string(builtinGroceryYaml())
          .replace(std::string(builtinGroceryYaml()).find("2.620, 3.589"), 12, "2.621, 3.589");
  EXPECT_NE(loadScenarioText(moved_block, "m.yaml").digest, base);
}

}  // namespace
}  // namespace ab
