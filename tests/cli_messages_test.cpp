// What a newcomer sees from the built tool (AB_TOOL) for common mistakes and first commands:
// readable ranges, `list` and the bare tool listing what there is, scenario names from
// `list scenarios`, render's --config. Each message is checked with its exit code.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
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
  EXPECT_NE(list.out.find("grocery-ci "), std::string::npos) << list.out;
  // A name and a file stem get past the scenario lookup; the bad -n then stops them cheaply.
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

}  // namespace
