// Loading scenarios: the built-in store matches the reference project's world, every shipped file
// loads, and keys the file leaves out keep the structs' defaults.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/scenario/load.hpp"

namespace ab {
namespace {

const std::string kScenarios = std::string(AB_SOURCE_DIR) + "/scenarios/";

TEST(ScenarioLoad, BuiltinStoreIsTheSeedsStore) {
  const ScenarioSet set = loadScenario("");
  EXPECT_EQ(set.source, "<built-in grocery>");
  ASSERT_EQ(set.configs.size(), 1u);
  const Scenario& s = set.configs[0];
  EXPECT_EQ(s.name, "grocery");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.episodes, 8);
  EXPECT_EQ(s.world.blocks.size(), 10u);
  EXPECT_EQ(s.world.shelves.size(), 8u);
  EXPECT_EQ(s.world.walls.size(), 4u);
  EXPECT_EQ(s.world.tables.size(), 1u);
  EXPECT_GT(s.world.items.size(), 30u);
  EXPECT_DOUBLE_EQ(s.robot.start.x_m, -5.0);
  EXPECT_DOUBLE_EQ(s.robot.start.y_m, 0.0);
  EXPECT_DOUBLE_EQ(s.robot.start.yaw_rad, 0.0);
  EXPECT_TRUE(s.robot.noise_enabled);
  // The main job is the whole pick mission: camera, lidar map, planner, IK arm.
  EXPECT_EQ(s.mission.strategy, "autonomous");
  EXPECT_TRUE(s.robot.camera.enabled);
  EXPECT_TRUE(s.mapping.enabled);
  EXPECT_EQ(s.arm.strategy, "ik");
  EXPECT_DOUBLE_EQ(s.world.floor_size_m[0], 30.0);
  EXPECT_DOUBLE_EQ(s.world.floor_size_m[1], 16.1);
  EXPECT_DOUBLE_EQ(s.world.tables[0].center_m[0], -13.74);
  for (const ShelfUnit& u : s.world.shelves) {
    EXPECT_DOUBLE_EQ(u.size_m[0], 15.0);
    EXPECT_DOUBLE_EQ(u.center_m[0], 4.0);
    ASSERT_EQ(u.board_heights_m.size(), 2u);
  }
  // Every block stands on a board (block bottom = board top) inside a shelf unit.
  for (const Block& b : s.world.blocks) {
    bool on_shelf = false;
    for (const ShelfUnit& u : s.world.shelves) {
      const bool inside = std::abs(b.center_m[0] - u.center_m[0]) < 0.5 * u.size_m[0] &&
                          std::abs(b.center_m[1] - u.center_m[1]) < 0.5 * u.size_m[1];
      for (double h : u.board_heights_m) {
        on_shelf = on_shelf || (inside && std::abs(b.center_m[2] - 0.5 * b.size_m - h) < 1e-9);
      }
    }
    EXPECT_TRUE(on_shelf) << b.center_m[0] << "," << b.center_m[1] << "," << b.center_m[2];
  }
  // No distractor overlaps a block.
  for (const Item& it : s.world.items) {
    for (const Block& b : s.world.blocks) {
      bool apart = false;
      for (int k = 0; k < 3; ++k) {
        apart =
            apart || std::abs(it.center_m[k] - b.center_m[k]) >= 0.5 * (it.size_m[k] + b.size_m);
      }
      EXPECT_TRUE(apart) << it.kind;
    }
  }
}

TEST(ScenarioLoad, BuiltinTextIsTheShippedFile) {
  std::ifstream in(kScenarios + "grocery.yaml", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(std::string(builtinGroceryYaml()), text.str());
  EXPECT_EQ(loadScenario(kScenarios + "grocery.yaml").digest, loadScenario("").digest);
}

TEST(ScenarioLoad, EveryShippedFileLoads) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    EXPECT_NO_THROW({
      const ScenarioSet set = loadScenario(entry.path().string());
      EXPECT_FALSE(set.configs.empty());
      EXPECT_EQ(set.digest.size(), 16u);
    }) << entry.path();
  }
  EXPECT_GE(files, 3);
}

TEST(ScenarioLoad, UmbmarkHallFitsBothSquares) {
  const Scenario s = loadScenario(kScenarios + "umbmark.yaml").configs[0];
  EXPECT_EQ(s.mission.strategy, "square");
  const double side = s.mission.square.side_m;
  // Corners of the clockwise (y <= 0) and counter-clockwise (y >= 0) squares from the origin.
  for (double x : {0.0, side}) {
    for (double y : {-side, 0.0, side}) {
      for (const BoxObstacle& w : s.world.walls) {
        const double dx = std::abs(x - w.center_m[0]) - 0.5 * w.size_m[0];
        const double dy = std::abs(y - w.center_m[1]) - 0.5 * w.size_m[1];
        EXPECT_GE(std::max(dx, dy), 2.0) << w.name;
      }
    }
  }
  EXPECT_TRUE(s.world.shelves.empty());
  EXPECT_TRUE(s.world.blocks.empty());
}

TEST(ScenarioLoad, CiIsTheStoreWithCameraMapAndAControlSweep) {
  const ScenarioSet ci = loadScenario(kScenarios + "ci.yaml");
  ASSERT_EQ(ci.configs.size(), 2u);
  EXPECT_EQ(ci.swept_keys, std::vector<std::string>{"control.velocity_matching"});
  EXPECT_FALSE(ci.configs[0].control.velocity_matching);
  EXPECT_TRUE(ci.configs[1].control.velocity_matching);
  EXPECT_EQ(ci.configs[0].episodes, 12);
  EXPECT_TRUE(ci.configs[0].robot.camera.enabled);
  EXPECT_TRUE(ci.configs[0].mapping.enabled);
  EXPECT_EQ(ci.configs[0].world.blocks.size(), 10u);
  EXPECT_EQ(ci.configs[0].name, "ci");
  // The store's world driven along the reference project's route with the reference project's
  // stack.
  const Scenario& c = ci.configs[0];
  EXPECT_EQ(c.mission.strategy, "waypoints");
  ASSERT_EQ(c.mission.waypoints.size(), 9u);
  const int actions[9] = {-1, 1, 0, 1, -1, 0, 1, 0, -1};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(c.mission.waypoints[i].action, actions[i]) << i;
  EXPECT_DOUBLE_EQ(c.mission.waypoints[2].x_m, 6.724);
  EXPECT_EQ(c.arm.strategy, "preset");
  EXPECT_EQ(c.world.items.size(), loadScenario("").configs[0].world.items.size());
}

TEST(ScenarioLoad, AbsentKeysKeepDefaults) {
  const ScenarioSet set = loadScenarioText("name: empty\n", "t.yaml");
  ASSERT_EQ(set.configs.size(), 1u);
  const Scenario& s = set.configs[0];
  const Scenario d;
  EXPECT_EQ(s.seed, d.seed);
  EXPECT_EQ(s.episodes, d.episodes);
  EXPECT_EQ(s.robot.wheels.tau_left_s, d.robot.wheels.tau_left_s);
  EXPECT_EQ(s.robot.lidar.rays, d.robot.lidar.rays);
  EXPECT_EQ(s.robot.lidar.fov_rad, d.robot.lidar.fov_rad);
  EXPECT_EQ(s.sim.physics_step_s, d.sim.physics_step_s);
  EXPECT_EQ(s.control.controller, d.control.controller);
  EXPECT_EQ(s.odometry.source, d.odometry.source);
  EXPECT_EQ(s.score.rpe_segment_lengths_m, d.score.rpe_segment_lengths_m);
  EXPECT_EQ(s.world.floor_size_m, d.world.floor_size_m);
  EXPECT_TRUE(s.world.walls.empty());
  EXPECT_FALSE(s.randomize.blocks);
  EXPECT_TRUE(s.randomize.params.empty());
  EXPECT_TRUE(set.swept_keys.empty());
  EXPECT_NO_THROW(loadScenarioText("", "empty.yaml"));
  EXPECT_NO_THROW(loadScenarioText("robot:\n", "null-section.yaml"));
}

TEST(ScenarioLoad, KeysFillTheirFields) {
  const std::string text =
      "robot:\n"
      "  wheels: {tau_left_s: 0.3, tau_right_s: 0.05}\n"
      "  base: {wheel_diameter_ratio: 1.002, track_scale: 1.01}\n"
      "  sway: {enabled: false}\n"
      "  noise: {enabled: false}\n"
      "  sensors: {lidar: {rays: 100, mask_first: 10, mask_last: 90}, compass: {noise_std_rad: "
      "0}}\n"
      "control: {controller: pure_pursuit, velocity_matching: true}\n"
      "odometry: {source: commands, heading: compass}\n"
      "mission: {strategy: square, square: {side_m: 3}}\n"
      "score: {rpe_segment_lengths_m: [0.5, 1]}\n"
      "world:\n"
      "  items: [{kind: can, center_m: [1, 2, 0.6], size_m: [0.07, 0.07, 0.12], color_rgb: [1, 0, "
      "0]}]\n";
  const Scenario s = loadScenarioText(text, "t.yaml").configs[0];
  EXPECT_EQ(s.robot.wheels.tau_left_s, 0.3);
  EXPECT_EQ(s.robot.base.wheel_diameter_ratio, 1.002);
  EXPECT_EQ(s.robot.base.track_scale, 1.01);
  EXPECT_FALSE(s.robot.sway.enabled);
  EXPECT_FALSE(s.robot.noise_enabled);
  EXPECT_EQ(s.robot.lidar.rays, 100);
  EXPECT_EQ(s.control.controller, std::string("pure_pursuit"));
  EXPECT_TRUE(s.control.velocity_matching);
  EXPECT_EQ(s.odometry.source, OdometrySource::Commands);
  EXPECT_EQ(s.odometry.heading, HeadingSource::Compass);
  EXPECT_EQ(s.mission.strategy, "square");
  EXPECT_EQ(s.mission.square.side_m, 3.0);
  EXPECT_EQ(s.score.rpe_segment_lengths_m, (std::vector<double>{0.5, 1}));
  ASSERT_EQ(s.world.items.size(), 1u);
  EXPECT_EQ(s.world.items[0].kind, "can");
  EXPECT_EQ(s.world.items[0].center_m[2], 0.6);
}

TEST(ScenarioLoad, OptionsWinOverTheFile) {
  LoadOptions o;
  o.seed = 77;
  o.episodes = 3;
  const Scenario s = loadScenarioText("seed: 5\nepisodes: 100\n", "t.yaml", o).configs[0];
  EXPECT_EQ(s.seed, 77u);
  EXPECT_EQ(s.episodes, 3);
}

}  // namespace
}  // namespace ab
