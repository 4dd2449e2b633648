// End-to-end tests of the built aislebench tool: byte-identical CSVs for any -j, from run to
// run and across --shard splits once merged; --episode rows; exit 2 with file:line:key on bad
// input; a CVODE failure as status=error rows. Runs AB_TOOL on AB_SOURCE_DIR/scenarios/ci.yaml
// (AB_E2E_EPISODES episodes if set).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "batch/results/csv_reader.hpp"
#include "batch/results/result_csv.hpp"
#include "e2e_episode_count.hpp"

namespace {

namespace fs = std::filesystem;

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

struct Result {
  int exit_code = -1;
  std::string err;
};

class E2e : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("ab_e2e_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // Runs the tool with `args` (each shell-quoted), stdout discarded, stderr captured.
  static Result tool(const std::vector<std::string>& args) {
    std::string cmd = quote(AB_TOOL);
    for (const std::string& a : args) cmd += " " + quote(a);
    const fs::path err = dir_ / "stderr.txt";
    cmd += " >/dev/null 2>" + quote(err.string());
    const int status = std::system(cmd.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = readFile(err);
    return r;
  }

  // `aislebench run ci.yaml extra... -o NAME`, expecting success; returns the CSV bytes.
  // AB_E2E_EPISODES, when set, gives the episode count unless `extra` has its own -n.
  static std::string runCi(const std::string& name, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"run", ci()};
    const std::string n = ab::test::e2eEpisodes();
    if (!n.empty() && std::find(extra.begin(), extra.end(), "-n") == extra.end())
      args.insert(args.end(), {"-n", n});
    args.insert(args.end(), extra.begin(), extra.end());
    const std::string out = (dir_ / name).string();
    args.insert(args.end(), {"-o", out});
    const Result r = tool(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out + ".json")) << "manifest beside " << out;
    return readFile(out);
  }

  static std::string ci() { return std::string(AB_SOURCE_DIR) + "/scenarios/ci.yaml"; }

  static fs::path dir_;
};

fs::path E2e::dir_;

TEST_F(E2e, CsvIsByteIdenticalForAnyJobsAndFromRunToRun) {
  const std::string j1 = runCi("j1.csv", {"-j", "1"});
  ASSERT_FALSE(j1.empty());
  EXPECT_GE(std::count(j1.begin(), j1.end(), '\n'), 3) << "header and at least two rows";
  EXPECT_EQ(runCi("j2.csv", {"-j", "2"}), j1) << "-j 2 differs from -j 1";
  EXPECT_EQ(runCi("j8.csv", {"-j", "8"}), j1) << "-j 8 differs from -j 1";
  EXPECT_EQ(runCi("j8_again.csv", {"-j", "8"}), j1) << "a second -j 8 run differs";
  EXPECT_EQ(runCi("j1_again.csv", {"-j", "1"}), j1) << "a second -j 1 run differs";
}

// The particle filter and the IK restarts draw from the episode's Stack stream, the camera's
// noise from its Camera stream: none may depend on which worker ran the episode.
TEST_F(E2e, LocalizerAndNoisyCameraAreByteIdenticalForAnyJobs) {
  const std::vector<std::string> sets = {"-n",    "2",
                                         "--set", "localization.method=mcl",
                                         "--set", "robot.sensors.camera.pixel_noise_std=4"};
  std::vector<std::string> j1 = sets, j2 = sets;
  j1.insert(j1.end(), {"-j", "1"});
  j2.insert(j2.end(), {"-j", "2"});
  const std::string serial = runCi("mcl_j1.csv", j1);
  ASSERT_FALSE(serial.empty());
  EXPECT_EQ(runCi("mcl_j2.csv", j2), serial);
}

TEST_F(E2e, ShardsMergeToTheWholeRun) {
  const std::string whole = runCi("whole.csv", {"-j", "2"});
  runCi("shard1.csv", {"-j", "2", "--shard", "1/2"});
  runCi("shard2.csv", {"-j", "2", "--shard", "2/2"});
  const fs::path merged = dir_ / "merged.csv";
  // Inputs in reverse order on purpose: merge sorts.
  const Result r = tool({"merge", (dir_ / "shard2.csv").string(), (dir_ / "shard1.csv").string(),
                         "-o", merged.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readFile(merged), whole);
  // A shard missing is refused, not silently merged.
  const Result missing =
      tool({"merge", (dir_ / "shard1.csv").string(), "-o", (dir_ / "half.csv").string()});
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find("missing"), std::string::npos) << missing.err;
}

TEST_F(E2e, SingleEpisodeWritesTheBatchRows) {
  const std::string whole = runCi("whole_for_episode.csv", {"-j", "2"});
  const std::string single = runCi("episode1.csv", {"--episode", "1"});
  // Expected: the header and every row of episode 1, as the full batch wrote them.
  const ab::CsvTable table = ab::parseCsv(whole, "whole_for_episode.csv");
  const std::size_t episode_col = table.requireColumn("episode");
  std::string expected = ab::csvLine(table.header) + "\n";
  for (const auto& row : table.rows)
    if (row[episode_col] == "1") expected += ab::csvLine(row) + "\n";
  ASSERT_NE(expected, ab::csvLine(table.header) + "\n") << "ci.yaml needs at least 2 episodes";
  EXPECT_EQ(single, expected);
}

// A wheel lag of 1 ns passes the schema (it is positive) but makes the wheel ODE so stiff that
// CVODE (sim.drive_integrator: cvode_adams) runs out of steps within a physics step: every row
// is status=error with the solver's flag in the message, and the tool exits 3.
TEST_F(E2e, SolverFailureBecomesAnErrorRow) {
  const fs::path out = dir_ / "stiff.csv";
  const Result r =
      tool({"run", ci(), "-n", "1", "--set", "robot.wheels.tau_left_s=1e-9", "--set",
            "sim.drive_integrator=cvode_adams", "-o", out.string()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const ab::CsvTable table = ab::parseCsv(readFile(out), "stiff.csv");
  ASSERT_FALSE(table.rows.empty());
  for (const auto& row : table.rows) {
    EXPECT_EQ(row[table.requireColumn("status")], "error");
    const std::string& message = row[table.requireColumn("message")];
    EXPECT_EQ(message.rfind("CVODE: CVode failed with CV_TOO_MUCH_WORK (-1): ", 0), 0u) << message;
  }
}

// Expects `run <args>` to exit 2 and stderr to match `pattern` (an ECMAScript regex).
void expectBadInput(const Result& r, const std::string& pattern) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(pattern)))
      << "stderr: " << r.err << "\nwanted: " << pattern;
  EXPECT_EQ(r.err.rfind("aislebench: ", 0), 0u) << r.err;
}

std::string escapeRegex(const std::string& s) {
  return std::regex_replace(s, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
}

TEST_F(E2e, BadScenarioFilesExitTwoWithFileLineKey) {
  const fs::path bad_yaml = dir_ / "bad_yaml.yaml";
  writeFile(bad_yaml, "seed: 1\nepisodes: [1, 2\nname: x\n");
  expectBadInput(tool({"run", bad_yaml.string(), "-o", (dir_ / "x.csv").string()}),
                 escapeRegex(bad_yaml.string()) + ":[0-9]+");

  const fs::path unknown = dir_ / "unknown_key.yaml";
  writeFile(unknown, "seed: 1\nrobot:\n  no_such_key: 3\n");
  expectBadInput(tool({"run", unknown.string(), "-o", (dir_ / "x.csv").string()}),
                 escapeRegex(unknown.string()) + ":3: [a-z_.]*no_such_key");

  const fs::path range = dir_ / "out_of_range.yaml";
  writeFile(range, "seed: 1\nrobot:\n  wheels:\n    tau_left_s: -1.0\n");
  expectBadInput(tool({"run", range.string(), "-o", (dir_ / "x.csv").string()}),
                 escapeRegex(range.string()) + ":4: [a-z_.]*tau_left_s");

  const fs::path missing = dir_ / "does_not_exist.yaml";
  expectBadInput(tool({"run", missing.string(), "-o", (dir_ / "x.csv").string()}),
                 escapeRegex(missing.string()));
  EXPECT_FALSE(fs::exists(dir_ / "x.csv")) << "no output on bad input";
}

TEST_F(E2e, BadCommandLinesExitTwo) {
  const std::string out = (dir_ / "y.csv").string();
  expectBadInput(tool({"run", ci(), "--no-such-flag", "-o", out}), "no-such-flag");
  expectBadInput(tool({"run", ci(), "-j", "0", "-o", out}), "-j");
  expectBadInput(tool({"run", ci(), "--shard", "3/2", "-o", out}), "--shard");
  expectBadInput(tool({"run", ci(), "--episode", "100000", "-o", out}), "--episode");
  expectBadInput(tool({"run", ci(), "--set", "no.such.key=1", "-o", out}), "no\\.such\\.key");
  expectBadInput(tool({"run", ci(), "--seed", "-5", "-o", out}), "seed");
  expectBadInput(tool({"merge", (dir_ / "nothing.csv").string(), "-o", out}), "nothing\\.csv");
  expectBadInput(tool({"frobnicate"}), "frobnicate");
  expectBadInput(tool({"merge", out}), "--output");
  expectBadInput(tool({}), "name a command");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(E2e, ListCommands) {
  EXPECT_EQ(tool({"list", "metrics"}).exit_code, 0);
  EXPECT_EQ(tool({"list", "scenarios"}).exit_code, 0);
  EXPECT_EQ(tool({"list", "nonsense"}).exit_code, 2);
}

}  // namespace
