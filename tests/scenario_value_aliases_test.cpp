// The old spellings of scenario values (mapping.rule, planner.smoother, perception.detector:
// seed), of keys (mapping.seed.*) and of the renamed shipped scenario (seed-waypoints): each is
// read as its primary name from a file, --set and a matrix alike, and an unknown value's message
// lists them.
#include <gtest/gtest.h>

#include <filesystem>

#include "robot/api/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/value_aliases.hpp"

namespace ab {
namespace {

const std::string kScenarios = std::string(AB_SOURCE_DIR) + "/scenarios/";

ScenarioSet withSets(const std::vector<std::string>& sets, const std::string& text = "") {
  LoadOptions options;
  for (const std::string& s : sets) options.overrides.push_back(parseOverride(s));
  return loadScenarioText(text, "<test>", options);
}

TEST(ScenarioValueAliases, EveryAliasNamesAnotherSpellingOfTheSameKey) {
  ASSERT_FALSE(valueAliases().empty());
  for (const ValueAlias& a : valueAliases()) {
    EXPECT_NE(a.alias, a.name) << a.key;
    EXPECT_EQ(canonicalValue(a.key, a.alias), a.name);
    EXPECT_EQ(canonicalValue(a.key, a.name), a.name);  // a primary name maps to itself
  }
  EXPECT_EQ(canonicalValue("mapping.rule", "logodds"), "logodds");
  EXPECT_EQ(canonicalValue("control.controller", "seed"), "seed");  // only listed keys
}

TEST(ScenarioValueAliases, OldAndNewSpellingsLoadTheSameScenario) {
  const Scenario old_s =
      withSets({"mapping.rule=seed", "planner.smoother=seed", "perception.detector=seed"})
          .configs.front();
  const Scenario new_s = withSets({"mapping.rule=hit_count", "planner.smoother=goal_progress",
                                   "perception.detector=rgb_box"})
                             .configs.front();
  const Scenario other =
      withSets({"mapping.rule=logodds", "planner.smoother=none", "perception.detector=hsv"})
          .configs.front();
  EXPECT_EQ(old_s.mapping.rule, new_s.mapping.rule);
  EXPECT_EQ(old_s.planner.smoother, new_s.planner.smoother);
  EXPECT_EQ(old_s.perception.detector, new_s.perception.detector);
  EXPECT_NE(old_s.mapping.rule, other.mapping.rule);
  EXPECT_NE(old_s.planner.smoother, other.planner.smoother);
  EXPECT_NE(old_s.perception.detector, other.perception.detector);

  // In a file as in --set.
  const Scenario in_file =
      withSets({},
               "mapping: {rule: seed}\nplanner: {smoother: seed}\nperception: {detector: seed}\n")
          .configs.front();
  EXPECT_EQ(in_file.mapping.rule, new_s.mapping.rule);
  EXPECT_EQ(in_file.planner.smoother, new_s.planner.smoother);
  EXPECT_EQ(in_file.perception.detector, new_s.perception.detector);
}

TEST(ScenarioValueAliases, AMatrixColumnShowsThePrimaryName) {
  const ScenarioSet set =
      withSets({}, "matrix: {planner.smoother: [seed, goal_progress, shortcut]}\n");
  ASSERT_EQ(set.configs.size(), 3u);
  EXPECT_EQ(set.configs[0].swept.front().second, "goal_progress");
  EXPECT_EQ(set.configs[1].swept.front().second, "goal_progress");
  EXPECT_EQ(set.configs[2].swept.front().second, "shortcut");
  EXPECT_EQ(set.configs[0].planner.smoother, set.configs[1].planner.smoother);
}

TEST(ScenarioKeyAliases, TheOldKeysSetTheHitCountRuleInFileSetAndMatrix) {
  EXPECT_EQ(canonicalKey("mapping.seed.cap"), "mapping.hit_count.cap");
  EXPECT_EQ(canonicalKey("mapping.seed"), "mapping.hit_count");
  EXPECT_EQ(canonicalKey("mapping.seeds.cap"), "mapping.seeds.cap");  // whole names only
  EXPECT_EQ(canonicalKey("seed"), "seed");
  const ScenarioSet set =
      withSets({"mapping.seed.threshold=0.7"},
               "mapping: {seed: {cap: 2.5}}\nmatrix: {mapping.seed.increment: [0.01, 0.02]}\n");
  ASSERT_EQ(set.configs.size(), 2u);
  for (const Scenario& s : set.configs) {
    EXPECT_DOUBLE_EQ(s.mapping.hit_count.cap, 2.5);
    EXPECT_DOUBLE_EQ(s.mapping.hit_count.threshold, 0.7);
    EXPECT_EQ(s.swept.front().first, "mapping.hit_count.increment");  // the primary key
  }
  EXPECT_DOUBLE_EQ(set.configs[0].mapping.hit_count.increment, 0.01);
  EXPECT_DOUBLE_EQ(set.configs[1].mapping.hit_count.increment, 0.02);
  // An old key and its new spelling in one matrix are one key given twice.
  EXPECT_THROW(withSets({}, "matrix: {mapping.seed.cap: [1], mapping.hit_count.cap: [2]}\n"),
               InputError);
}

TEST(ScenarioValueAliases, AnUnknownValueListsTheOldSpellings) {
  try {
    withSets({"mapping.rule=sede"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("hit_count, logodds"), std::string::npos) << text;
    EXPECT_NE(text.find("old spellings: seed = hit_count"), std::string::npos) << text;
  }
}

TEST(ScenarioValueAliases, TheRenamedScenarioLoadsUnderItsOldPath) {
  ASSERT_FALSE(std::filesystem::exists(kScenarios + "seed-waypoints.yaml"));
  const ScenarioSet old_path = loadScenario(kScenarios + "seed-waypoints.yaml");
  const ScenarioSet new_path = loadScenario(kScenarios + "reference-waypoints.yaml");
  EXPECT_EQ(old_path.source, new_path.source);
  EXPECT_EQ(old_path.digest, new_path.digest);
  EXPECT_EQ(old_path.configs.front().name, "reference-waypoints");
  EXPECT_EQ(renamedScenarioPath(kScenarios + "no-such.yaml"), kScenarios + "no-such.yaml");
}

}  // namespace
}  // namespace ab
