// The SCENARIO argument of `run` and `render`: a path, or a shipped scenario's name (its file
// name without .yaml, what `aislebench list scenarios` prints, the one set of names); anything
// else is bad input naming the argument, the nearest name and the shipped names.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "robot/api/input_error.hpp"
#include "sim/scenario/load.hpp"
#include "sim/scenario/scenario_name.hpp"

namespace ab::cli {
namespace {

namespace fs = std::filesystem;

const std::string kDir = std::string(AB_SOURCE_DIR) + "/scenarios";

TEST(CliScenarioName, PathsAndListedNamesResolve) {
  EXPECT_EQ(resolveScenario("", kDir), "");
  EXPECT_EQ(resolveScenario(kDir + "/ci.yaml", kDir), kDir + "/ci.yaml");
  EXPECT_EQ(fs::path(resolveScenario("ci", kDir)), fs::path(kDir) / "ci.yaml");
  // Every listed name is its file's stem and the name the file gives itself.
  const std::vector<std::string> names = shippedScenarioNames(kDir);
  EXPECT_GT(names.size(), 3u);
  for (const std::string& name : names) {
    const fs::path file = resolveScenario(name, kDir);
    EXPECT_EQ(file, fs::path(kDir) / (name + ".yaml"));
    EXPECT_EQ(loadScenario(file.string()).configs.front().name, name) << file;
  }
  // The built-in store is the shipped grocery.yaml, listed once under its name.
  EXPECT_EQ(loadScenario("").configs.front().name, "grocery");
  EXPECT_EQ(std::count(names.begin(), names.end(), "grocery"), 1);
}

TEST(CliScenarioName, TheOldNamesOfTheCiAutonomousAndPlannerScenariosStillResolve) {
  EXPECT_EQ(fs::path(resolveScenario("grocery-ci", kDir)), fs::path(kDir) / "ci.yaml");
  EXPECT_EQ(fs::path(resolveScenario("grocery-autonomous", kDir)),
            fs::path(kDir) / "autonomous.yaml");
  EXPECT_EQ(fs::path(resolveScenario("grocery-planners", kDir)), fs::path(kDir) / "planners.yaml");
}

TEST(CliScenarioName, ATypoGetsTheNearestName) {
  for (const std::string& typo : {std::string("refernce-waypoints"), std::string("umbmrk"),
                                  kDir + "/refernce-waypoints.yaml"}) {
    try {
      resolveScenario(typo, kDir);
      FAIL() << "no error for " << typo;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
    }
  }
  try {
    resolveScenario("zzzzzzzzzzzzzz", kDir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
}

TEST(CliScenarioName, TheOldNameOfARenamedScenarioResolvesToItsFile) {
  const fs::path renamed = fs::path(kDir) / "reference-waypoints.yaml";
  EXPECT_EQ(fs::path(resolveScenario("seed-waypoints", kDir)), renamed);
  EXPECT_EQ(fs::path(resolveScenario(kDir + "/seed-waypoints.yaml", kDir)), renamed);
  EXPECT_EQ(fs::path(resolveScenario("reference-waypoints", kDir)), renamed);
}

TEST(CliScenarioName, AnUnknownNameIsBadInputThatPointsToTheList) {
  try {
    resolveScenario("no-such-scenario", kDir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string text = e.what();
    EXPECT_EQ(e.file(), "no-such-scenario");
    EXPECT_NE(text.find("no shipped scenario has this name"), std::string::npos) << text;
    EXPECT_NE(text.find("ci"), std::string::npos) << text;
    EXPECT_NE(text.find("aislebench list scenarios"), std::string::npos) << text;
  }
  try {
    resolveScenario("missing/file.yaml", kDir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ab::cli
