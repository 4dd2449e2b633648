// Loading user components from plugins, through the built tool (AB_TOOL): a plugin controller
// that rebuilds the built-in bearing controller gives the built-in's bytes and is recorded in
// the manifest; bad plugins and bad component names or parameters are exit 2 with a message
// naming the cause; a plugin controller that throws or returns NaN gives error rows (exit 3);
// --check-determinism passes the built-ins and names the episode a device-entropy plugin changed;
// a plugin path smoother and exploration strategy run in the built-in stack.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "robot/api/plugin_api.hpp"
#include "tests/tool_runner.hpp"

namespace {

using Result = ab::test::ToolResult;
Result tool(const std::string& args) { return ab::test::runTool(args); }

std::string plugin(const std::string& name) {
  return std::string(AB_PLUGIN_DIR) + "/libab_test_plugin_" + name + ".so";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class PluginLoading : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("ab_plugins_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }
  // Two episodes of the waypoint route with the wheel-speed matching fix on.
  const std::string route_ = std::string(AB_SOURCE_DIR) +
                             "/scenarios/reference-waypoints.yaml -n 2 -j 2 "
                             "--set control.velocity_matching=true";
  // The plugin's own parameters as the route's control section sets the built-in's.
  const std::string as_route_ =
      " --set control.params.velocity_matching=1 --set control.params.bearing_retry_rad=0.05";
  std::filesystem::path dir_;
};

TEST_F(PluginLoading, APluginBearingControllerGivesTheBuiltInBytes) {
  const Result builtin = tool("run " + route_ + " -o " + out("builtin.csv"));
  ASSERT_EQ(builtin.code, 0) << builtin.out;
  const Result mine =
      tool("run " + route_ + " --plugin " + plugin("bearing") +
           " --set control.controller=plugin_bearing" + as_route_ + " -o " + out("plugin.csv"));
  ASSERT_EQ(mine.code, 0) << mine.out;
  EXPECT_EQ(slurp(out("builtin.csv")), slurp(out("plugin.csv")));
  const std::string manifest = slurp(out("plugin.csv.json"));
  EXPECT_NE(manifest.find("\"plugins\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"sha256\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("plugin-bearing 1.0"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("controller plugin_bearing"), std::string::npos) << manifest;
  EXPECT_EQ(slurp(out("builtin.csv.json")).find("\"plugins\""), std::string::npos);
}

TEST_F(PluginLoading, ItsOwnParameterChangesTheRun) {
  const Result slow = tool("run " + route_ + " --plugin " + plugin("bearing") +
                           " --set control.controller=plugin_bearing"
                           " --set control.params.drive_gain=0.5 -o " +
                           out("slow.csv"));
  ASSERT_EQ(slow.code, 0) << slow.out;
  const Result builtin = tool("run " + route_ + " -o " + out("builtin.csv"));
  ASSERT_EQ(builtin.code, 0) << builtin.out;
  EXPECT_NE(slurp(out("slow.csv")), slurp(out("builtin.csv")));
}

// A scenario names its plugins itself (`plugins:`, relative to the file); the run, a replay
// and the report's re-simulation load them from there or from the manifest.
TEST_F(PluginLoading, AScenarioListsItsPluginsRelativeToItself) {
  const std::filesystem::path rel = std::filesystem::relative(plugin("bearing"), dir_);
  std::ofstream(dir_ / "mine.yaml") << "base: " AB_SOURCE_DIR "/scenarios/reference-waypoints.yaml\n"
                                    << "plugins: [" << rel.string() << "]\n"
                                    << "control: {controller: plugin_bearing}\n";
  const Result mine = tool("run " + out("mine.yaml") + " -n 2 -j 2 -o " + out("mine.csv"));
  ASSERT_EQ(mine.code, 0) << mine.out;
  EXPECT_NE(slurp(out("mine.csv.json")).find("controller plugin_bearing"), std::string::npos);
  // Listed in the file and given with --plugin: one library, loaded once (no duplicate name).
  const Result both = tool("run " + out("mine.yaml") + " -n 2 --plugin " + plugin("bearing") +
                           " -o " + out("both.csv"));
  ASSERT_EQ(both.code, 0) << both.out;
  EXPECT_EQ(slurp(out("mine.csv")), slurp(out("both.csv")));
  const Result replay = tool("replay " + out("mine.yaml") + " --episode 1 --at 5 -o " +
                             out("frame.png"));
  EXPECT_EQ(replay.code, 0) << replay.out;
  // A missing library is reported at its line of the scenario.
  std::ofstream(dir_ / "missing.yaml") << "base: mine.yaml\n"
                                       << "plugins:\n  - libnot_there.so\n";
  const Result missing = tool("run " + out("missing.yaml") + " -o " + out("x.csv"));
  EXPECT_EQ(missing.code, 2) << missing.out;
  EXPECT_NE(missing.out.find("missing.yaml:3: plugins: "), std::string::npos) << missing.out;
  EXPECT_NE(missing.out.find("no such file"), std::string::npos) << missing.out;
}

TEST_F(PluginLoading, BadPluginsAreBadInput) {
  struct Case {
    std::string path, says;
  };
  for (const Case& c :
       {Case{out("missing.so"), "no such file"},
        Case{std::string(AB_SOURCE_DIR) + "/README.md", "not a loadable shared library"},
        Case{plugin("not_a_plugin"), "not an aislebench plugin"},
        Case{plugin("bad_abi"), "plugin ABI " + std::to_string(AISLEBENCH_PLUGIN_ABI + 99) +
                                    ", this aislebench speaks ABI " +
                                    std::to_string(AISLEBENCH_PLUGIN_ABI)},
        Case{plugin("duplicate"), "'bearing' is already registered by built-in"}}) {
    const Result r = tool("run " + route_ + " --plugin " + c.path + " -o " + out("x.csv"));
    EXPECT_EQ(r.code, 2) << c.path << "\n" << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(c.path), std::string::npos) << r.out;  // the message names the file
  }
}

TEST_F(PluginLoading, UnknownComponentsAndParametersAreBadInputAtLoad) {
  const Result name = tool("run " + route_ + " --set control.controller=my_pid -o " + out("x.csv"));
  EXPECT_EQ(name.code, 2) << name.out;
  EXPECT_NE(name.out.find("control.controller"), std::string::npos) << name.out;
  EXPECT_NE(name.out.find("unknown controller 'my_pid'; registered: bearing, pure_pursuit"),
            std::string::npos)
      << name.out;
  const Result param = tool("run " + route_ + " --plugin " + plugin("bearing") +
                            " --set control.controller=plugin_bearing"
                            " --set control.params.drive_gian=1 -o " +
                            out("x.csv"));
  EXPECT_EQ(param.code, 2) << param.out;
  EXPECT_NE(param.out.find("control.params.drive_gian"), std::string::npos) << param.out;
  EXPECT_NE(param.out.find("this component has drive_gain"), std::string::npos) << param.out;
  const Result range = tool("run " + route_ + " --plugin " + plugin("bearing") +
                            " --set control.controller=plugin_bearing"
                            " --set control.params.drive_gain=7 -o " +
                            out("x.csv"));
  EXPECT_EQ(range.code, 2) << range.out;
  EXPECT_NE(range.out.find("must be in [0, 2]"), std::string::npos) << range.out;
  EXPECT_FALSE(std::filesystem::exists(out("x.csv")));
}

TEST_F(PluginLoading, AFailingControllerGivesErrorRowsNamingIt) {
  for (const std::string& kind : {std::string("throwing"), std::string("nan")}) {
    const std::string name = kind == "nan" ? "nan_controller" : kind;
    const Result r = tool("run " + route_ + " --plugin " + plugin(kind) +
                          " --set control.controller=" + name + " -o " + out(kind + ".csv"));
    EXPECT_EQ(r.code, 3) << r.out;
    const std::string csv = slurp(out(kind + ".csv"));
    EXPECT_NE(csv.find(",error,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("controller '" + name + "'"), std::string::npos) << csv;
    EXPECT_NE(csv.find(kind == "nan" ? "non-finite wheel command" : "the test controller gave up"),
              std::string::npos)
        << csv;
  }
}

// The stack's smaller parts: a plugin smoother that returns the path as it is gives the bytes
// of planner.smoother: none; a plugin exploration strategy drives the autonomous mission, its
// parameters checked at load and its failure an error row naming it.
TEST_F(PluginLoading, APluginSmootherAndExplorationStrategyRunInTheStack) {
  std::ofstream(dir_ / "queries.yaml")
      << "base: " AB_SOURCE_DIR "/scenarios/grocery.yaml\n"
      << "robot: {sensors: {camera: {enabled: false}}}\n"
      << "mapping: {enabled: false}\n"
      << "mission: {strategy: plan_queries, queries: {count: 4, min_distance_m: 3.0}}\n"
      << "planner: {name: rrtconnect, smoother: none}\n";
  const std::string queries = "run " + out("queries.yaml") + " -n 2 -j 2 ";
  const Result none = tool(queries + "-o " + out("none.csv"));
  ASSERT_EQ(none.code, 0) << none.out;
  const Result mine = tool(queries + "--plugin " + plugin("parts") +
                           " --set planner.smoother=plugin_unchanged -o " + out("mine.csv"));
  ASSERT_EQ(mine.code, 0) << mine.out;
  EXPECT_EQ(slurp(out("none.csv")), slurp(out("mine.csv")));
  EXPECT_NE(slurp(out("mine.csv.json")).find("path smoother plugin_unchanged"), std::string::npos);
  const Result shortcut = tool(queries + "--set planner.smoother=shortcut -o " + out("sc.csv"));
  ASSERT_EQ(shortcut.code, 0) << shortcut.out;
  EXPECT_NE(slurp(out("none.csv")), slurp(out("sc.csv")));

  const std::string autonomous = "run " AB_SOURCE_DIR "/scenarios/autonomous.yaml -n 1 --plugin " +
                                 plugin("parts") +
                                 " --set exploration.strategy=plugin_frontier"
                                 " --set sim.max_time_s=60 ";
  const Result explored = tool(autonomous + "-o " + out("explored.csv"));
  ASSERT_EQ(explored.code, 0) << explored.out;
  EXPECT_NE(slurp(out("explored.csv.json")).find("exploration strategy plugin_frontier"),
            std::string::npos);
  const std::string builtin_run =
      "run " AB_SOURCE_DIR "/scenarios/autonomous.yaml -n 1 --set sim.max_time_s=60 ";
  const Result builtin = tool(builtin_run + "-o " + out("builtin.csv"));
  ASSERT_EQ(builtin.code, 0) << builtin.out;
  EXPECT_NE(slurp(out("explored.csv")), slurp(out("builtin.csv")));
  const Result nearer =
      tool(autonomous + "--set exploration.params.min_distance_m=3 -o " + out("nearer.csv"));
  ASSERT_EQ(nearer.code, 0) << nearer.out;
  EXPECT_NE(slurp(out("explored.csv")), slurp(out("nearer.csv")));

  const Result typo = tool(autonomous + "--set exploration.params.min_dist=1 -o " + out("x.csv"));
  EXPECT_EQ(typo.code, 2) << typo.out;
  EXPECT_NE(typo.out.find("exploration.params.min_dist: unknown parameter"), std::string::npos)
      << typo.out;
  const Result failing = tool(autonomous + "--set exploration.params.fail=1 -o " + out("f.csv"));
  EXPECT_EQ(failing.code, 3) << failing.out;
  const std::string failed = slurp(out("f.csv"));
  EXPECT_NE(failed.find("exploration strategy 'plugin_frontier': the test strategy gave up"),
            std::string::npos)
      << failed;
  const Result listed = tool("list components --plugin " + plugin("parts"));
  EXPECT_NE(listed.out.find("exploration.params.min_distance_m"), std::string::npos) << listed.out;
  EXPECT_NE(listed.out.find("path smoother (planner.smoother)"), std::string::npos) << listed.out;
}

TEST_F(PluginLoading, ListComponentsShowsThePluginsParameters) {
  const Result r = tool("list components --plugin " + plugin("bearing"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("pure_pursuit"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plugin_bearing"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("control.params.drive_gain"), std::string::npos) << r.out;
}

TEST_F(PluginLoading, CheckDeterminismPassesTheBuiltInsAndCatchesDeviceEntropy) {
  const Result ok = tool("run " + route_ + " --check-determinism -o " + out("ok.csv"));
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("gave the same 2 rows byte for byte"), std::string::npos) << ok.out;
  const Result bad =
      tool("run " + route_ + " --plugin " + plugin("random") +
           " --set control.controller=random_controller --check-determinism -o " + out("bad.csv"));
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_NE(bad.out.find("--check-determinism: config 0 episode 0 differs in column "),
            std::string::npos)
      << bad.out;
}

}  // namespace
