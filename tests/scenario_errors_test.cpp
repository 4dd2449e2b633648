// Scenario input errors: every class of problem names the right file, 1-based line and dotted
// key, and no input crashes the loader.
#include <gtest/gtest.h>

#include "sim/scenario/load.hpp"

namespace ab {
namespace {

struct Where {
  std::string file;
  int line = -1;
  std::string key;
  std::string message;
};

Where errorOf(const std::string& text, const LoadOptions& options = {}) {
  try {
    loadScenarioText(text, "t.yaml", options);
  } catch (const InputError& e) {
    return {e.file(), e.line(), e.key(), e.what()};
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

void expectError(const std::string& text, int line, const std::string& key,
                 const std::string& fragment = "") {
  const Where w = errorOf(text);
  EXPECT_EQ(w.file, "t.yaml") << text;
  EXPECT_EQ(w.line, line) << w.message;
  EXPECT_EQ(w.key, key) << w.message;
  if (!fragment.empty()) {
    EXPECT_NE(w.message.find(fragment), std::string::npos) << w.message;
  }
}

TEST(ScenarioErrors, MalformedYamlGivesTheParserLine) {
  expectError("name: x\nrobot:\n  wheels: {tau_left_s: 0.1\n", 4, "", "malformed YAML");
  expectError("a: [1, 2\nb: 3\n", 2, "");
  expectError("name: x\n  bad indent: 1\n", 2, "");
}

TEST(ScenarioErrors, MissingFileIsLineZero) {
  try {
    loadScenario("/nonexistent/dir/s.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/s.yaml");
    EXPECT_EQ(e.line(), 0);
  }
  try {
    loadScenario("/tmp");  // a directory
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(ScenarioErrors, WrongType) {
  expectError("seed: 1\nrobot:\n  wheels:\n    tau_left_s: fast\n", 4, "robot.wheels.tau_left_s",
              "expected a number");
  expectError("control:\n  velocity_matching: 3\n", 2, "control.velocity_matching",
              "true or false");
  expectError("robot:\n  sensors:\n    lidar:\n      rays: 1.5\n", 4, "robot.sensors.lidar.rays");
  expectError("robot: 5\n", 1, "robot", "expected a map");
  expectError("episodes: [1]\n", 1, "episodes");
  expectError("seed: -3\n", 1, "seed");
  expectError("world:\n  walls:\n    - {center_m: [0, 0], size_m: [1]}\n", 3,
              "world.walls[0].size_m", "2 numbers");
  expectError("- a\n- b\n", 1, "", "map of keys");
}

TEST(ScenarioErrors, OutOfRange) {
  expectError("robot:\n  wheels:\n    tau_right_s: -0.1\n", 3, "robot.wheels.tau_right_s", "> 0");
  expectError("robot:\n  base: {track_scale: 0}\n", 2, "robot.base.track_scale");
  expectError(
      "world:\n  items:\n    - kind: can\n      center_m: [0, 0, 1]\n      size_m: [1, 1, 1]\n"
      "      color_rgb: [1, 2, 0]\n",
      6, "world.items[0].color_rgb", "in [0, 1]");
  expectError("episodes: 0\n", 1, "episodes");
  expectError("mission:\n  waypoints:\n    - [0, 1]\n    - [2, 3, 7]\n", 4, "mission.waypoints[1]");
}

TEST(ScenarioErrors, CrossKeyChecksNameTheKeyLine) {
  expectError("sim:\n  physics_step_s: 0.016\n  control_step_s: 0.04\n", 3, "sim.control_step_s",
              "whole multiple");
  expectError("robot:\n  sensors:\n    lidar:\n      rays: 100\n      mask_last: 583\n", 5,
              "robot.sensors.lidar.mask_last", "below rays");
  // Keys the file leaves out are reported at line 0.
  expectError("sim:\n  physics_step_s: 0.05\n", 0, "sim.control_step_s");
  expectError(
      "world:\n  shelves:\n    - center_m: [0, 0]\n      size_m: [5, 0.5]\n"
      "      height_m: 1\n      board_heights_m: [0.5, 1.2]\n",
      6, "world.shelves[0].board_heights_m");
  expectError("randomize:\n  blocks: true\n  block_count: 3\n", 3, "randomize.block_count",
              "slots");
}

TEST(ScenarioErrors, UnknownEnumValueListsTheAllowedOnes) {
  expectError("control:\n  controller: pid\n", 2, "control.controller", "bearing, pure_pursuit");
  expectError("odometry:\n  source: gps\n", 2, "odometry.source", "encoders, commands");
}

TEST(ScenarioErrors, AutonomousMissionNeedsItsSensorsMapAndIk) {
  // The keys are absent from the file, so the error has no line of its own.
  expectError("mission:\n  strategy: autonomous\n", 0, "robot.sensors.camera.enabled",
              "mission 'autonomous' needs it");
  expectError("mission: {strategy: autonomous}\nrobot: {sensors: {camera: {enabled: true}}}\n"
              "mapping: {enabled: true}\n",
              0, "arm.strategy", "must be ik");
}

TEST(ScenarioErrors, UnknownKeySuggestsTheNearest) {
  expectError("name: x\nrobot:\n  wheels:\n    tau_lft_s: 0.1\n", 4, "robot.wheels.tau_lft_s",
              "did you mean 'tau_left_s'");
  expectError("robott:\n  wheels: {}\n", 1, "robott", "did you mean 'robot'");
  expectError("world:\n  walls:\n    - {center_m: [0, 0], size_m: [1, 1], colour: red}\n", 3,
              "world.walls[0].colour");
  expectError("world:\n  walls:\n    - {size_m: [1, 1]}\n", 3, "world.walls[0].center_m",
              "missing");
  expectError("seed: 1\nseed: 2\n", 2, "seed", "duplicate");
  expectError("robot:\n  wheels:\n    tau_left_s: {uniform: [0.1, 0.2], normal: 1}\n", 3,
              "robot.wheels.tau_left_s.normal");
}

TEST(ScenarioErrors, RangesAreCheckedLikeValues) {
  expectError("robot:\n  wheels:\n    tau_left_s: {uniform: [-1, 0.2]}\n", 3,
              "robot.wheels.tau_left_s.uniform", "> 0");
  expectError("robot:\n  wheels:\n    tau_left_s: {uniform: [0.3, 0.2]}\n", 3,
              "robot.wheels.tau_left_s.uniform", "lo <= hi");
  expectError("sim:\n  physics_step_s: {uniform: [0.01, 0.02]}\n", 2, "sim.physics_step_s",
              "expected a number");  // draws are for robot keys only
}

TEST(ScenarioErrors, OverrideErrorsNameSet) {
  LoadOptions o;
  o.overrides = {parseOverride("robot.wheels.tau_left_s=-2")};
  Where w = errorOf("name: x\n", o);
  EXPECT_EQ(w.file, "--set");
  EXPECT_EQ(w.line, 0);
  EXPECT_EQ(w.key, "robot.wheels.tau_left_s");

  o.overrides = {parseOverride("robot.wheels.tau_lft_s=1")};
  w = errorOf("name: x\n", o);
  EXPECT_EQ(w.file, "--set");
  EXPECT_EQ(w.key, "robot.wheels.tau_lft_s");
  EXPECT_NE(w.message.find("robot.wheels.tau_left_s"), std::string::npos) << w.message;

  o.overrides = {parseOverride("control.velocity_matching=[1,")};
  w = errorOf("name: x\n", o);
  EXPECT_EQ(w.file, "--set");
  EXPECT_EQ(w.key, "control.velocity_matching");

  // A --set value replacing a file value: the error is the override's, not the file's line.
  o.overrides = {parseOverride("robot.wheels.tau_left_s=abc")};
  w = errorOf("robot:\n  wheels:\n    tau_left_s: 0.1\n", o);
  EXPECT_EQ(w.file, "--set");
  EXPECT_EQ(w.line, 0);

  for (const char* bad : {"novalue", "=3", "a..b=1", "a b=1"}) {
    try {
      parseOverride(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "--set");
      EXPECT_EQ(e.line(), 0);
    }
  }
  o.overrides.clear();
  o.episodes = 0;
  EXPECT_THROW(loadScenarioText("", "t.yaml", o), InputError);
}

TEST(ScenarioErrors, MatrixErrorsNameTheEntry) {
  expectError("matrix:\n  control.velocity_matching: [false, maybe]\n", 2,
              "control.velocity_matching", "true or false");
  expectError("matrix:\n  control.velocity_matchin: [false, true]\n", 2,
              "matrix.control.velocity_matchin", "did you mean 'control.velocity_matching'");
  expectError("matrix:\n  control.velocity_matching: []\n", 2, "matrix.control.velocity_matching");
  expectError("matrix:\n  robot.wheels.tau_left_s:\n    - 0.1\n    - -0.2\n", 4,
              "robot.wheels.tau_left_s");
}

TEST(ScenarioErrors, NeverCrashesOnOddInput) {
  const char* inputs[] = {"\t",
                          "{",
                          "}",
                          "[",
                          "&a [*a]",
                          "*x",
                          "? [1]: 2\n",
                          "a: !!binary x\n",
                          "robot: {wheels: [1, 2]}\n",
                          "world: {walls: 3}\n",
                          "world: {walls: [3]}\n",
                          "mission: {waypoints: [[1]]}\n",
                          "mission: {waypoints: [[1, 2, 3, 4]]}\n",
                          "matrix: 3\n",
                          "matrix: {seed: 3}\n",
                          "base: /nonexistent.yaml\n",
                          "seed: 99999999999999999999999\n",
                          "robot: {start: {x_m: 1e999}}\n",
                          "robot: {start: {x_m: .nan}}\n",
                          "\xff\xfe",
                          "a: b: c\n",
                          "world: {floor: {size_m: [1, 1]}}\n",
                          "--- 1\n--- 2\n"};
  for (const char* text : inputs) {
    try {
      loadScenarioText(text, "t.yaml");
    } catch (const InputError&) {
    }
  }
  SUCCEED();
}

}  // namespace
}  // namespace ab
