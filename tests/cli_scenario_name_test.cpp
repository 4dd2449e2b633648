// The SCENARIO argument of `run` and `render`: a path, the file name of a shipped scenario
// without .yaml, or the NAME `aislebench list scenarios` prints; anything else is bad input
// naming the argument and the shipped names.
#include <gtest/gtest.h>

#include <filesystem>

#include "bench/cli/scenario_name.hpp"
#include "core/robot/input_error.hpp"
#include "core/scenario/load.hpp"

namespace ab::cli {
namespace {

namespace fs = std::filesystem;

const std::string kDir = std::string(AB_SOURCE_DIR) + "/scenarios";

TEST(CliScenarioName, PathsStemsAndListedNamesResolve) {
  EXPECT_EQ(resolveScenario("", kDir), "");
  EXPECT_EQ(resolveScenario(kDir + "/ci.yaml", kDir), kDir + "/ci.yaml");
  EXPECT_EQ(fs::path(resolveScenario("ci", kDir)), fs::path(kDir) / "ci.yaml");
  // Every name `list scenarios` prints for a shipped file loads a scenario of that name.
  int names = 0;
  for (const auto& entry : fs::directory_iterator(kDir)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = loadScenario(entry.path().string()).configs.front().name;
    const std::string file = resolveScenario(name, kDir);
    EXPECT_EQ(loadScenario(file).configs.front().name, name) << name;
    EXPECT_EQ(fs::path(resolveScenario(entry.path().stem().string(), kDir)), entry.path());
    ++names;
  }
  EXPECT_GT(names, 3);
  // The built-in store's name resolves too.
  const std::string builtin = loadScenario("").configs.front().name;
  EXPECT_EQ(loadScenario(resolveScenario(builtin, kDir)).configs.front().name, builtin);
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
