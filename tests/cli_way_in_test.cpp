// What a new user meets on the way from the first run to their own code: output that names
// scenarios and files as they were typed, one set of scenario names with suggestions for typos,
// the tool's own note for -j above the cores (never a library's raw warning), the key
// reference `list keys` that `list components` and `run --help` point to, and an installed
// copy of the tool reading the scenarios under its own prefix.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "tests/tool_runner.hpp"

namespace ab {
namespace {

namespace fs = std::filesystem;
using test::runTool;

// A scratch directory of this test's own, emptied first.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ab_cli_way_in_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A short batch: one episode cut at 2 simulated seconds (status timeout, exit 0).
const std::string kShort = " -n 1 --episode 0 --set sim.max_time_s=2";

TEST(CliWayIn, TheSummaryNamesTheScenarioAndTheFilesAsTyped) {
  const fs::path dir = scratch("summary");
  // The tool runs in `dir`, so -o is relative to it.
  const std::string command =
      "cd " + dir.string() + " && " + AB_TOOL + " run ci" + kShort + " -o rel.csv 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  for (int c; (c = std::fgetc(pipe)) != EOF;) out += static_cast<char>(c);
  ASSERT_EQ(::pclose(pipe), 0) << out;
  EXPECT_NE(out.find("Summary of ci (2 configurations):"), std::string::npos) << out;
  EXPECT_NE(out.find("results: rel.csv; manifest: rel.csv.json\n"), std::string::npos) << out;
  EXPECT_EQ(out.find(AB_SOURCE_DIR), std::string::npos) << "an absolute path:\n" << out;
  EXPECT_TRUE(fs::exists(dir / "rel.csv"));
}

TEST(CliWayIn, ListScenariosPrintsEachNameOnceAndNoCheckoutPath) {
  const test::ToolResult list = runTool("list scenarios");
  ASSERT_EQ(list.code, 0) << list.out;
  EXPECT_EQ(list.out.find(AB_SOURCE_DIR), std::string::npos) << list.out;
  for (const char* name : {"grocery ", "ci ", "reference-waypoints ", "autonomous "}) {
    const std::size_t at = list.out.find(std::string("\n") + name);
    ASSERT_NE(at, std::string::npos) << name << "\n" << list.out;
    EXPECT_EQ(list.out.find(std::string("\n") + name, at + 1), std::string::npos)
        << name << " listed twice\n"
        << list.out;
  }
  EXPECT_EQ(list.out.find("grocery-ci"), std::string::npos) << list.out;
}

TEST(CliWayIn, ATypoInAScenarioNameGetsASuggestionFromTheListedNames) {
  const test::ToolResult r = runTool("run refernce-waypoints");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("did you mean 'reference-waypoints'?"), std::string::npos) << r.out;
  // The error lists the names `list scenarios` prints, not other spellings.
  EXPECT_NE(r.out.find("shipped: autonomous, ci, grocery, planners, reference-waypoints"),
            std::string::npos)
      << r.out;
  const test::ToolResult path = runTool("run scenarios/refernce-waypoints.yaml");
  EXPECT_EQ(path.code, 2) << path.out;
  // An old name still runs (scripts written with it keep working).
  const test::ToolResult old = runTool("run grocery-ci --set episodes=0");
  EXPECT_EQ(old.code, 2) << old.out;
  EXPECT_EQ(old.out.find("no shipped scenario"), std::string::npos) << old.out;
}

TEST(CliWayIn, JobsAboveTheCoresGetTheToolsNoteNotTbbsWarning) {
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  const fs::path dir = scratch("jobs");
  const test::ToolResult r = runTool("run umbmark -n 2 --set sim.max_time_s=2 -j " +
                                     std::to_string(cores + 1) + " -o " + (dir / "j.csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("TBB Warning"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-j " + std::to_string(cores + 1) + " is more than the"), std::string::npos)
      << r.out;
}

TEST(CliWayIn, ListKeysIsTheReferenceTheOtherCommandsPointTo) {
  const test::ToolResult keys = runTool("list keys control.safety");
  ASSERT_EQ(keys.code, 0) << keys.out;
  EXPECT_EQ(keys.out.rfind("KEY ", 0), 0u) << keys.out;
  EXPECT_NE(keys.out.find("control.safety.margin_m"), std::string::npos) << keys.out;
  EXPECT_EQ(keys.out.find("control.drive_speed_rad_s"), std::string::npos) << keys.out;
  const test::ToolResult typo = runTool("list keys robot.whels");
  EXPECT_EQ(typo.code, 2) << typo.out;
  EXPECT_NE(typo.out.find("did you mean 'robot.wheels'?"), std::string::npos) << typo.out;
  EXPECT_NE(runTool("list components").out.find("aislebench list keys"), std::string::npos);
  EXPECT_NE(runTool("run --help").out.find("aislebench list keys"), std::string::npos);
}

// Interrupted after 3 rows (the signal test hook: at a point defined by work), then resumed: the
// summary's speed is that of the rows the second invocation ran, and it says how many it took
// from the journal.
TEST(CliWayIn, AResumedRunsSpeedCountsOnlyTheEpisodesItRan) {
  const fs::path dir = scratch("resume");
  const std::string run = std::string(AB_TOOL) +
                          " run umbmark -n 8 -j 1 --set sim.max_time_s=2 -o " +
                          (dir / "r.csv").string();
  const std::string command = "AISLEBENCH_TEST_SIGNAL=3:INT " + run + " > /dev/null 2>&1; echo " +
                              "first=$?; " + run + " --resume 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  for (int c; (c = std::fgetc(pipe)) != EOF;) out += static_cast<char>(c);
  ASSERT_EQ(::pclose(pipe), 0) << out;
  ASSERT_NE(out.find("first=130"), std::string::npos) << out;
  const std::size_t at = out.find(" episodes run now (");
  ASSERT_NE(at, std::string::npos) << out;
  const std::size_t from = out.find(" came from the journal", at);
  ASSERT_NE(from, std::string::npos) << out;
  const int now = std::stoi(out.substr(out.rfind(' ', at - 1) + 1));
  const int journal = std::stoi(out.substr(out.rfind(' ', from - 1) + 1));
  EXPECT_GE(journal, 3) << out;
  EXPECT_EQ(now + journal, 8) << out;
}

// A copy of the tool under PREFIX/bin reads PREFIX/share/aislebench/scenarios, whatever the
// current directory: a scenario that exists only there is listed and runs.
TEST(CliWayIn, AnInstalledToolReadsTheScenariosUnderItsPrefix) {
  const fs::path prefix = scratch("prefix");
  fs::create_directories(prefix / "bin");
  const fs::path shipped = prefix / "share" / "aislebench" / "scenarios";
  fs::create_directories(shipped);
  fs::copy_file(AB_TOOL, prefix / "bin" / "aislebench");
  for (const char* f : {"grocery.yaml", "umbmark.yaml"})
    fs::copy_file(fs::path(AB_SOURCE_DIR) / "scenarios" / f, shipped / f);
  std::ofstream(shipped / "installed-only.yaml") << "base: umbmark.yaml\nname: installed-only\n";
  // Started from PATH, as an installed tool is: the loader then knows only its name.
  const std::string tool = "PATH=" + (prefix / "bin").string() + ":/usr/bin:/bin aislebench";
  const std::string command = "cd / && " + tool + " list scenarios 2>&1 && " + tool +
                              " run installed-only" + kShort + " -o " +
                              (prefix / "r.csv").string() + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  for (int c; (c = std::fgetc(pipe)) != EOF;) out += static_cast<char>(c);
  ASSERT_EQ(::pclose(pipe), 0) << out;
  EXPECT_NE(out.find("\ninstalled-only "), std::string::npos) << out;
  EXPECT_EQ(out.find("\nci "), std::string::npos) << "the source tree's list:\n" << out;
  EXPECT_NE(out.find("Summary of installed-only"), std::string::npos) << out;
}

}  // namespace
}  // namespace ab
