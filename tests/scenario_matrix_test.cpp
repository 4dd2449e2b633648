// --set overrides (nested keys, lists, new maps) and the matrix: cartesian product in file
// order with the last key fastest, swept values as written.
#include <gtest/gtest.h>

#include "sim/scenario/load.hpp"

namespace ab {
namespace {

LoadOptions sets(std::initializer_list<const char*> lines) {
  LoadOptions o;
  for (const char* l : lines) o.overrides.push_back(parseOverride(l));
  return o;
}

TEST(ScenarioOverride, ParsesKeyAndValue) {
  const Override o = parseOverride("robot.wheels.tau_left_s=0.3");
  EXPECT_EQ(o.key, "robot.wheels.tau_left_s");
  EXPECT_EQ(o.value, "0.3");
  EXPECT_EQ(parseOverride("name=a=b").value, "a=b");
}

TEST(ScenarioOverride, SetsNestedAndListValues) {
  const std::string text = "robot:\n  wheels:\n    tau_left_s: 0.1\n";
  const Scenario s = loadScenarioText(text, "t.yaml",
                                      sets({"robot.wheels.tau_left_s=0.3",
                                            "robot.sensors.lidar.rays=600",  // creates the maps
                                            "score.rpe_segment_lengths_m=[0.5, 1.5]",
                                            "mission.waypoints=[[1, 2], [3, 4, 1]]",
                                            "control.controller=pure_pursuit", "seed=9"}))
                         .configs[0];
  EXPECT_EQ(s.robot.wheels.tau_left_s, 0.3);
  EXPECT_EQ(s.robot.wheels.tau_right_s, WheelLagParams{}.tau_right_s);
  EXPECT_EQ(s.robot.lidar.rays, 600);
  EXPECT_EQ(s.score.rpe_segment_lengths_m, (std::vector<double>{0.5, 1.5}));
  ASSERT_EQ(s.mission.waypoints.size(), 2u);
  EXPECT_EQ(s.mission.waypoints[1].action, 1);
  EXPECT_EQ(s.control.controller, std::string("pure_pursuit"));
  EXPECT_EQ(s.seed, 9u);
}

TEST(ScenarioOverride, LaterOverridesWinAndWholeSectionsWork) {
  const Scenario s = loadScenarioText("", "t.yaml",
                                      sets({"robot.wheels={tau_left_s: 0.4, tau_right_s: 0.2}",
                                            "robot.wheels.tau_right_s=0.25"}))
                         .configs[0];
  EXPECT_EQ(s.robot.wheels.tau_left_s, 0.4);
  EXPECT_EQ(s.robot.wheels.tau_right_s, 0.25);
}

TEST(ScenarioOverride, UnknownKeyIsRejected) {
  try {
    loadScenarioText("", "t.yaml", sets({"robot.wheel.tau_left_s=1"}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--set");
    EXPECT_EQ(e.key(), "robot.wheel.tau_left_s");
  }
  EXPECT_THROW(loadScenarioText("", "t.yaml", sets({"planner.nme=rrt"})), InputError);
  EXPECT_THROW(loadScenarioText("", "t.yaml", sets({"base=x.yaml"})), InputError);
}

TEST(ScenarioMatrix, CartesianProductLastKeyFastest) {
  const std::string text =
      "episodes: 2\n"
      "matrix:\n"
      "  control.velocity_matching: [false, true]\n"
      "  robot.wheels.tau_left_s: [0.05, 0.3, 0.6]\n";
  const ScenarioSet set = loadScenarioText(text, "t.yaml");
  EXPECT_EQ(set.swept_keys,
            (std::vector<std::string>{"control.velocity_matching", "robot.wheels.tau_left_s"}));
  ASSERT_EQ(set.configs.size(), 6u);
  const double taus[3] = {0.05, 0.3, 0.6};
  const char* tau_text[3] = {"0.05", "0.3", "0.6"};
  for (int i = 0; i < 6; ++i) {
    const Scenario& s = set.configs[i];
    EXPECT_EQ(s.control.velocity_matching, i >= 3) << i;
    EXPECT_EQ(s.robot.wheels.tau_left_s, taus[i % 3]) << i;
    ASSERT_EQ(s.swept.size(), 2u);
    EXPECT_EQ(s.swept[0], (std::pair<std::string, std::string>{"control.velocity_matching",
                                                               i >= 3 ? "true" : "false"}));
    EXPECT_EQ(s.swept[1].first, "robot.wheels.tau_left_s");
    EXPECT_EQ(s.swept[1].second, tau_text[i % 3]);
    EXPECT_EQ(s.episodes, 2);
  }
}

TEST(ScenarioMatrix, MatrixWinsOverOverridesAndListsSweep) {
  const std::string text =
      "matrix:\n"
      "  score.rpe_segment_lengths_m: [[1, 2], [4]]\n"
      "  robot.wheels.tau_left_s: [0.2]\n";
  const ScenarioSet set = loadScenarioText(text, "t.yaml", sets({"robot.wheels.tau_left_s=0.9"}));
  ASSERT_EQ(set.configs.size(), 2u);
  EXPECT_EQ(set.configs[0].score.rpe_segment_lengths_m, (std::vector<double>{1, 2}));
  EXPECT_EQ(set.configs[1].score.rpe_segment_lengths_m, (std::vector<double>{4}));
  EXPECT_EQ(set.configs[0].swept[0].second, "[1, 2]");
  EXPECT_EQ(set.configs[1].robot.wheels.tau_left_s, 0.2);
}

TEST(ScenarioMatrix, MatrixFromSetAndNoMatrix) {
  const ScenarioSet set = loadScenarioText(
      "", "t.yaml", sets({"matrix={control.controller: [bearing, pure_pursuit]}"}));
  ASSERT_EQ(set.configs.size(), 2u);
  EXPECT_EQ(set.configs[1].control.controller, std::string("pure_pursuit"));
  const ScenarioSet plain = loadScenarioText("seed: 3\n", "t.yaml");
  ASSERT_EQ(plain.configs.size(), 1u);
  EXPECT_TRUE(plain.configs[0].swept.empty());
}

}  // namespace
}  // namespace ab
