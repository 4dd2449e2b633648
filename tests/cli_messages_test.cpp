// What a newcomer sees from the built tool (AB_TOOL) for common mistakes and first commands:
// readable ranges, `list` and the bare tool listing what there is, scenario names from
// `list scenarios` (old names too), render's --config, every component name and key value
// checked at load, the run summary of a planner study. Each message is checked with its exit code.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/tool_runner.hpp"

namespace {

using Result = ab::test::ToolResult;
Result tool(const std::string& args) { return ab::test::runTool(args); }

const std::string kCi = std::string(AB_SOURCE_DIR) + "/scenarios/ci.yaml";

TEST(CliMessages, CountsBelowOneSayMustBeAtLeastOne) {
  for (const char* option : {"-n 0", "-j 0", "--episodes=-3"}) {
    const Result r = tool("run " + kCi + " " + std::string(option));
    EXPECT_EQ(r.code, 2) << option << "\n" << r.out;
    EXPECT_NE(r.out.find("must be ≥ 1, got "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("1797"), std::string::npos) << r.out;
    EXPECT_LT(r.out.size(), 200u) << r.out;
  }
  const Result episode = tool("run " + kCi + " --episode -1");
  EXPECT_EQ(episode.code, 2) << episode.out;
  EXPECT_NE(episode.out.find("must be ≥ 0, got -1"), std::string::npos) << episode.out;
  const Result word = tool("run " + kCi + " -n many");
  EXPECT_EQ(word.code, 2) << word.out;
  EXPECT_NE(word.out.find("must be a whole number ≥ 1, got 'many'"), std::string::npos) << word.out;
}

TEST(CliMessages, ListAloneListsWhatCanBeListed) {
  const Result r = tool("list");
  EXPECT_EQ(r.code, 0) << r.out;
  for (const char* what : {"list metrics", "list planners", "list scenarios"})
    EXPECT_NE(r.out.find(what), std::string::npos) << what << "\n" << r.out;
  EXPECT_EQ(r.out.find("required"), std::string::npos) << r.out;
}

// The bare tool and --help name every command, one line each.
TEST(CliMessages, TheBareToolAndHelpListEveryCommand) {
  const Result bare = tool("");
  const Result help = tool("--help");
  EXPECT_EQ(bare.code, 2) << bare.out;
  EXPECT_EQ(help.code, 0) << help.out;
  for (const char* command : {"run", "merge", "list", "compare", "check", "report", "replay", "arm",
                              "import-webots", "render", "summarize", "reach"})
    for (const Result* r : {&bare, &help}) {
      const std::string line = std::string("\n  ") + command + " ";
      const std::size_t at = r->out.find(line);
      ASSERT_NE(at, std::string::npos) << command << "\n" << r->out;
      const std::size_t end = r->out.find('\n', at + 1);
      EXPECT_GT(end - at, line.size() + 10) << "a description on the same line: " << command;
    }
  EXPECT_NE(bare.out.find("name a command"), std::string::npos) << bare.out;
  EXPECT_EQ(bare.out.find("(run, merge or list)"), std::string::npos) << bare.out;
}

TEST(CliMessages, RunTakesTheNamesListScenariosPrints) {
  const Result list = tool("list scenarios");
  ASSERT_EQ(list.code, 0) << list.out;
  EXPECT_NE(list.out.find("\nci "), std::string::npos) << list.out;
  // Listed names (and an old one) get past the scenario lookup; the bad -n then stops them.
  for (const char* name : {"grocery-ci", "ci", "grocery"}) {
    const Result r = tool(std::string("run ") + name + " --set episodes=0");
    EXPECT_EQ(r.code, 2) << name << "\n" << r.out;
    EXPECT_EQ(r.out.find("no shipped scenario"), std::string::npos) << name << "\n" << r.out;
    EXPECT_EQ(r.out.find("cannot read file"), std::string::npos) << name << "\n" << r.out;
  }
  const Result unknown = tool("run grocry");
  EXPECT_EQ(unknown.code, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("grocry: no such file, and no shipped scenario has this name"),
            std::string::npos)
      << unknown.out;
  EXPECT_NE(unknown.out.find("aislebench list scenarios"), std::string::npos) << unknown.out;
}

TEST(CliMessages, RenderConfigOutsideTheMatrixNamesTheRange) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / "ab_cli_messages_render").string();
  const Result r = tool("render " + kCi + " --config 2 --episode 0 -o " + dir);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--config"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("config 2 is beyond the scenario's 2 configurations (0..1)"),
            std::string::npos)
      << r.out;
  const Result negative = tool("render " + kCi + " --config -1 --episode 0 -o " + dir);
  EXPECT_EQ(negative.code, 2) << negative.out;
  EXPECT_NE(negative.out.find("must be ≥ 0, got -1"), std::string::npos) << negative.out;
  std::filesystem::remove_all(dir);
}

// A planner name no planner has is bad input at load (exit 2, no CSV), from --set or a file, for
// every command that simulates; not error rows while episodes run.
TEST(CliMessages, AnUnknownPlannerIsBadInputAtLoad) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "ab_cli_messages_planner";
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "out.csv").string();
  const Result set = tool("run -n 1 --set planner.name=rrtconect -o " + csv);
  EXPECT_EQ(set.code, 2) << set.out;
  EXPECT_NE(
      set.out.find("aislebench: --set: planner.name: unknown planner 'rrtconect'; registered: "
                   "rrt, rrtconnect"),
      std::string::npos)
      << set.out;
  EXPECT_EQ(set.out.find(": : "), std::string::npos) << set.out;
  EXPECT_FALSE(std::filesystem::exists(csv));
  const std::string yaml = (dir / "bad_planner.yaml").string();
  std::ofstream(yaml) << "base: builtin\nplanner: {name: nosuch}\n";
  const Result file = tool("run " + yaml + " -n 1 -o " + csv);
  EXPECT_EQ(file.code, 2) << file.out;
  EXPECT_NE(file.out.find(yaml + ":2: planner.name: unknown planner 'nosuch'"), std::string::npos)
      << file.out;
  for (const std::string& command :
       {"render " + yaml + " --episode 0 -o " + (dir / "pics").string(),
        "replay " + yaml + " --episode 0 --at 1 -o " + (dir / "ep.png").string()}) {
    const Result r = tool(command);
    EXPECT_EQ(r.code, 2) << command << "\n" << r.out;
    EXPECT_NE(r.out.find("unknown planner 'nosuch'"), std::string::npos) << command << "\n"
                                                                         << r.out;
  }
  std::filesystem::remove_all(dir);
}

// Every key that names a component or a method rejects a wrong value at load, naming the key
// and the values it takes; the old spellings of the reference project's methods are taken.
TEST(CliMessages, EveryNamedValueIsCheckedAtLoad) {
  for (const char* key :
       {"control.controller", "mission.strategy", "exploration.strategy", "localization.method",
        "localization.map", "mapping.rule", "planner.smoother",
        "perception.detector", "arm.strategy", "odometry.source", "odometry.heading"}) {
    const Result r = tool(std::string("run -n 1 --set ") + key + "=nosuch -o /dev/null");
    EXPECT_EQ(r.code, 2) << key << "\n" << r.out;
    EXPECT_NE(r.out.find(std::string("--set: ") + key + ": unknown"), std::string::npos)
        << key << "\n"
        << r.out;
    EXPECT_NE(r.out.find("'nosuch'"), std::string::npos) << key << "\n" << r.out;
  }
  // The old spellings pass the value checks; the bad episode count then stops the run cheaply.
  for (const char* old :
       {"mapping.rule=seed", "planner.smoother=seed", "perception.detector=seed"}) {
    const Result r = tool(std::string("run --set ") + old + " --set episodes=0");
    EXPECT_EQ(r.code, 2) << old << "\n" << r.out;
    EXPECT_EQ(r.out.find("unknown"), std::string::npos) << old << "\n" << r.out;
    EXPECT_NE(r.out.find("episodes"), std::string::npos) << old << "\n" << r.out;
  }
  // The renamed scenario under its old name loads (its one configuration is named).
  const Result renamed = tool("render seed-waypoints --config 1 --episode 0 -o /dev/null");
  EXPECT_EQ(renamed.code, 2) << renamed.out;
  EXPECT_EQ(renamed.out.find("no shipped scenario"), std::string::npos) << renamed.out;
  EXPECT_NE(renamed.out.find("config 1 is beyond the scenario's 1 configuration"),
            std::string::npos)
      << renamed.out;
}

// A planner study drives nowhere and collects nothing: its summary says what it measured.
TEST(CliMessages, ThePlannerStudySummaryShowsPlansNotBlocks) {
  const std::string csv =
      (std::filesystem::temp_directory_path() / "ab_cli_messages_planners.csv").string();
  const Result r = tool("run planners -n 1 -j 2 --set mission.queries.count=1 -o " + csv);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("plans per episode: mean 1.0; path length / shortest: median "),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("blocks collected"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("odometry drift"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("simulated s per wall s"), std::string::npos) << r.out;
  for (const char* suffix : {"", ".json", ".timing.json"}) std::filesystem::remove(csv + suffix);
}

// A usage mistake points to the help of the command it was made in; a missing positional is
// named as the synopsis spells it.
TEST(CliMessages, AUsageErrorPointsToItsCommandsHelp) {
  const Result run = tool("run --bogus");
  EXPECT_EQ(run.code, 2) << run.out;
  EXPECT_NE(run.out.find("Run 'aislebench run --help' for usage."), std::string::npos) << run.out;
  const Result merge = tool("merge -o /dev/null");
  EXPECT_EQ(merge.code, 2) << merge.out;
  EXPECT_NE(merge.out.find("SHARD.csv is required"), std::string::npos) << merge.out;
  EXPECT_NE(merge.out.find("'aislebench merge --help'"), std::string::npos) << merge.out;
  const Result none = tool("nosuch");
  EXPECT_EQ(none.code, 2) << none.out;
  EXPECT_NE(none.out.find("Run 'aislebench --help' for usage."), std::string::npos) << none.out;
}

}  // namespace
