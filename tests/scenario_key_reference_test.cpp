// `aislebench list keys` comes from the schema tables: every key the loader accepts is listed
// with a type and a meaning line, no meaning names a key the loader would refuse, and defaults,
// units and ranges are those the tables validate with.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "sim/scenario/key_reference.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

TEST(ScenarioKeyReference, EveryKeyHasATypeAndAMeaningAndEveryMeaningAKey) {
  const std::vector<KeyInfo> keys = keyReference();
  ASSERT_GT(keys.size(), 200u);
  std::set<std::string> listed;
  for (const KeyInfo& k : keys) {
    EXPECT_FALSE(k.type.empty()) << k.key;
    EXPECT_FALSE(k.meaning.empty()) << k.key << ": no line in sim/scenario/key_meanings.cpp";
    EXPECT_TRUE(listed.insert(k.key).second) << k.key << " listed twice";
  }
  for (const std::string_view key : describedKeys())
    EXPECT_TRUE(listed.count(std::string(key))) << key << ": a meaning for no schema key";
}

TEST(ScenarioKeyReference, TypesDefaultsUnitsAndRangesAreTheSchemas) {
  const auto find = [](const std::string& key) {
    for (const KeyInfo& k : keyReference())
      if (k.key == key) return k;
    ADD_FAILURE() << key << " not listed";
    return KeyInfo{};
  };
  const KeyInfo tau = find("robot.wheels.tau_left_s");
  EXPECT_EQ(tau.unit, "s");
  EXPECT_EQ(tau.range, "> 0");
  EXPECT_NE(tau.type.find("uniform"), std::string::npos) << tau.type;  // robot keys draw
  // The listed default is what a file without the key loads.
  const Scenario loaded = loadScenarioText("episodes: 1\n", "<test>").configs.front();
  EXPECT_EQ(std::stod(tau.default_text), loaded.robot.wheels.tau_left_s);
  EXPECT_EQ(find("control.turn_speed_rad_s").unit, "rad/s");
  EXPECT_EQ(find("robot.base.slip_stiffness_n_per_m_s").unit, "N s/m");
  const KeyInfo smoother = find("planner.smoother");
  EXPECT_EQ(smoother.type, "name");
  EXPECT_EQ(smoother.range, "none | shortcut | bspline | goal_progress");
  EXPECT_EQ(find("robot.noise.enabled").type, "true | false");
  EXPECT_EQ(find("world.walls[].size_m").default_text, "(required)");
}

TEST(ScenarioKeyReference, APrefixSelectsItsSectionOnly) {
  const std::vector<KeyInfo> wheels = keyReference("robot.wheels");
  ASSERT_EQ(wheels.size(), 4u);
  for (const KeyInfo& k : wheels) EXPECT_EQ(k.key.rfind("robot.wheels.", 0), 0u) << k.key;
  EXPECT_TRUE(keyReference("robot.wheel").empty());  // whole names only
  const std::vector<KeyInfo> walls = keyReference("world.walls");
  EXPECT_GT(walls.size(), 3u);
  EXPECT_EQ(walls.front().key, "world.walls");
}

}  // namespace
}  // namespace ab
