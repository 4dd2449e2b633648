// mission.strategy: plan_queries in the schema: its keys and defaults, no demands on camera,
// arm or map, and bad values reported with file, line and key.
#include <gtest/gtest.h>

#include "sim/scenario/load.hpp"

namespace ab {
namespace {

const std::string kBase = "base: " AB_SOURCE_DIR "/scenarios/grocery.yaml\n";

InputError errorOf(const std::string& text) {
  try {
    loadScenarioText(kBase + text, "t.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", -1, "", "");
}

TEST(ScenarioPlanQueries, DefaultsAndKeys) {
  const ScenarioSet d = loadScenarioText(kBase + "mission: {strategy: plan_queries}\n", "t.yaml");
  EXPECT_EQ(d.configs.at(0).mission.strategy, "plan_queries");
  EXPECT_EQ(d.configs[0].mission.queries.count, 20);
  EXPECT_EQ(d.configs[0].mission.queries.min_distance_m, 3.0);
  const ScenarioSet s = loadScenarioText(
      kBase + "mission:\n  strategy: plan_queries\n  queries: {count: 7, min_distance_m: 0}\n",
      "t.yaml");
  EXPECT_EQ(s.configs[0].mission.queries.count, 7);
  EXPECT_EQ(s.configs[0].mission.queries.min_distance_m, 0.0);
}

TEST(ScenarioPlanQueries, NeedsNoCameraArmOrMapAndToleratesThem) {
  // Camera on, lidar off, mapping off, preset arm: all loads (the autonomous mission refuses it).
  const std::string odd =
      "mission: {strategy: plan_queries}\nrobot: {sensors: {camera: {enabled: true}, lidar: "
      "{enabled: false}}}\nmapping: {enabled: false}\narm: {strategy: preset}\n";
  EXPECT_NO_THROW(loadScenarioText(kBase + odd, "t.yaml"));
}

TEST(ScenarioPlanQueries, BadValuesNameFileLineAndKey) {
  // kBase is line 1, so the file's own lines start at 2.
  InputError e = errorOf("mission:\n  strategy: plan_queries\n  queries: {count: 0}\n");
  EXPECT_EQ(e.file(), "t.yaml");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "mission.queries.count");
  e = errorOf("mission:\n  queries:\n    min_distance_m: -1\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "mission.queries.min_distance_m");
  // The store's floor is 30 m x 16.1 m (diagonal 34.05 m): goals 40 m apart cannot exist.
  e = errorOf("mission:\n  strategy: plan_queries\n  queries: {min_distance_m: 40}\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "mission.queries.min_distance_m");
  EXPECT_NE(std::string(e.what()).find("diagonal"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace ab
