// Faults cost one row, run through the tool: a plugin program that segfaults, loops
// forever or allocates without bound in one episode gives that episode an error row naming the
// fault and the component (isolated workers, on by default with a plugin), the other rows are
// the fault-free run's bytes (a replacement worker's too, forked or started afresh) and the
// batch exits 3; SIGTERM ends an isolated batch with a hung episode and --resume finishes it;
// --check-determinism passes the default scenario (its second pass once crashed in OSMesa) and
// one scenario of every mission.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "batch/results/csv_reader.hpp"
#include "tests/tool_runner.hpp"

namespace {

using Result = ab::test::ToolResult;
Result tool(const std::string& args) { return ab::test::runTool(args); }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Faults : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("ab_faults_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }

  // The fault-free rows of three waypoint episodes (built in, in-process) and the chaos
  // program's run with `fault` on episode 1 (its seed's low 32 bits), isolated by default.
  std::string faultyArgs(const std::string& fault, const std::string& extra,
                         const std::string& csv) {
    const Result clean = tool("run " + route_ + " -j 2 -o " + out("clean.csv"));
    EXPECT_EQ(clean.code, 0) << clean.out;
    const ab::CsvTable t = ab::readCsvFile(out("clean.csv"));
    const std::uint64_t seed = std::stoull(t.rows.at(1).at(t.requireColumn("seed")));
    return "run " + route_ + " --plugin " + AB_CHAOS_PLUGIN +
           " --set program.name=chaos --set program.params." + fault +
           "_seed=" + std::to_string(seed & 0xffffffffu) + " " + extra + " -o " + out(csv);
  }
  Result faulty(const std::string& fault, const std::string& extra, const std::string& csv) {
    return tool(faultyArgs(fault, extra, csv));
  }
  // Episode 1's message, and whether episodes 0 and 2 are the clean run's bytes.
  void expectOnlyEpisodeOne(const std::string& csv, const std::string& message) {
    const ab::CsvTable clean = ab::readCsvFile(out("clean.csv"));
    const ab::CsvTable t = ab::readCsvFile(out(csv));
    ASSERT_EQ(t.rows.size(), 3u);
    EXPECT_EQ(t.rows[1][t.requireColumn("status")], "error");
    EXPECT_EQ(t.rows[1][t.requireColumn("message")], message);
    EXPECT_EQ(t.rows[0], clean.rows[0]);
    EXPECT_EQ(t.rows[2], clean.rows[2]);
  }

  const std::string route_ =
      std::string(AB_SOURCE_DIR) + "/scenarios/reference-waypoints.yaml -n 3";
  std::filesystem::path dir_;
};

TEST_F(Faults, ASegfaultCostsItsEpisodeOneRowNamingTheComponent) {
  const Result r = faulty("segfault", "-j 2", "segv.csv");
  EXPECT_EQ(r.code, 3) << r.out;
  expectOnlyEpisodeOne("segv.csv", "worker killed by SIGSEGV in robot program 'chaos'");
}

TEST_F(Faults, AReplacementWorkerAfterACrashGivesTheFirstWorkersBytes) {
  // -j 1: episode 2 runs in the worker forked after episode 1's crash.
  const Result r = faulty("segfault", "-j 1", "again.csv");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_EQ(r.out.find("starts the tool afresh"), std::string::npos) << r.out;
  expectOnlyEpisodeOne("again.csv", "worker killed by SIGSEGV in robot program 'chaos'");
}

TEST_F(Faults, WithAThreadStartedBeforeMainTheWorkersStartAfreshWithTheSameBytes) {
  // A thread a library started (the preload's) rules out forking: the workers are the tool
  // started again, which must give the same rows, a replacement's included.
  const std::string args = faultyArgs("segfault", "-j 1", "afresh.csv");
  setenv("LD_PRELOAD", AB_FOREIGN_THREAD_PRELOAD, 1);
  const Result r = tool(args);
  unsetenv("LD_PRELOAD");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("each isolated worker starts the tool afresh"), std::string::npos) << r.out;
  expectOnlyEpisodeOne("afresh.csv", "worker killed by SIGSEGV in robot program 'chaos'");
}

TEST_F(Faults, AnInfiniteLoopMeetsTheWallClockLimit) {
  const Result r = faulty("loop", "-j 2 --episode-wall-limit 8", "loop.csv");
  EXPECT_EQ(r.code, 3) << r.out;
  expectOnlyEpisodeOne("loop.csv", "wall-clock limit exceeded (8 s) in robot program 'chaos'");
}

TEST_F(Faults, UnboundedAllocationMeetsTheWorkerMemoryLimit) {
  // 512 MiB is also enough for an episode with the camera (llvmpipe) in the other rows.
  const Result r = faulty("alloc", "-j 2 --worker-memory 512", "alloc.csv");
  EXPECT_EQ(r.code, 3) << r.out;
  expectOnlyEpisodeOne("alloc.csv",
                       "worker exceeded its memory limit (--worker-memory 512 MiB) in robot "
                       "program 'chaos'");
}

TEST_F(Faults, IsolatedRowsEqualInProcessRowsForAnyJobs) {
  const Result a = tool("run " + route_ + " -j 2 -o " + out("threads.csv"));
  const Result b = tool("run " + route_ + " --isolate -j 1 -o " + out("one.csv"));
  const Result c = tool("run " + route_ + " --isolate -j 3 -o " + out("three.csv"));
  ASSERT_EQ(a.code + b.code + c.code, 0) << a.out << b.out << c.out;
  EXPECT_EQ(slurp(out("threads.csv")), slurp(out("one.csv")));
  EXPECT_EQ(slurp(out("threads.csv")), slurp(out("three.csv")));
}

TEST_F(Faults, SigtermEndsAnIsolatedBatchWithAHungEpisodeAndResumeFinishesIt) {
  // -j 1: episode 0 finishes, SIGTERM follows its journal record, episode 1 hangs; the batch
  // must end within the stop grace (10 s), not at the default wall-clock limit (16 minutes).
  const std::string args = faultyArgs("loop", "-j 1", "term.csv");
  setenv("AISLEBENCH_TEST_SIGNAL", "1:TERM", 1);
  const Result term = tool(args);
  unsetenv("AISLEBENCH_TEST_SIGNAL");
  EXPECT_EQ(term.code, 128 + 15) << term.out;
  // The stop message says what happens to the hung episode, not that it will finish.
  EXPECT_NE(term.out.find("the running ones have 10 s to finish and be saved, then are stopped, "
                          "and --resume reruns them"),
            std::string::npos)
      << term.out;
  EXPECT_FALSE(std::filesystem::exists(out("term.csv")));
  const Result resumed = tool(args + " --resume --episode-wall-limit 8");
  EXPECT_EQ(resumed.code, 3) << resumed.out;
  EXPECT_NE(resumed.out.find("resuming: 1 of 3 rows already done"), std::string::npos)
      << resumed.out;
  expectOnlyEpisodeOne("term.csv", "wall-clock limit exceeded (8 s) in robot program 'chaos'");
}

TEST_F(Faults, CheckDeterminismPassesTheDefaultScenarioAndEveryMission) {
  // The default scenario is the autonomous mission with the camera; then waypoints, UMBmark's
  // squares and planner-only queries (a shard of the planner matrix).
  for (const std::string& scenario :
       {std::string("-n 2"), std::string("reference-waypoints -n 2"), std::string("umbmark -n 1"),
        std::string("planners -n 1 --shard 1/12")}) {
    const Result r = tool("run " + scenario + " -j 2 --check-determinism -o " + out("d.csv"));
    EXPECT_EQ(r.code, 0) << scenario << "\n" << r.out;
    EXPECT_NE(r.out.find("a second pass in reverse order gave the same"), std::string::npos)
        << scenario << "\n"
        << r.out;
  }
}

TEST_F(Faults, CheckDeterminismRunsIsolatedToo) {
  const Result r = tool("run " + route_ + " -j 2 --isolate --check-determinism -o " + out("d.csv"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("gave the same 3 rows byte for byte"), std::string::npos) << r.out;
}

}  // namespace
