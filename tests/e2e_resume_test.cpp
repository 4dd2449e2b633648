// End-to-end fault test of the built tool (AB_TOOL): a batch killed by SIGKILL or stopped by
// SIGINT / SIGTERM, several times over, then `run --resume`d, must end with a CSV byte-identical
// to an uninterrupted run; a stop exits 128 + signal and says how to resume, also when the
// signal lands on a thread a library started before main. The signals come at points defined by
// work (the tool's AISLEBENCH_TEST_SIGNAL hook: right after its N-th journalled row), never by
// time, so the verdict is the same on a fast, slow or loaded machine.
// AB_E2E_EPISODES, when set, replaces the 5 episodes per configuration.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "e2e_episode_count.hpp"
#include "robot/rng/rng.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

constexpr int kJobs = 2;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Whole records in a journal: one line each after the header line.
long journalRows(const fs::path& path) {
  const std::string text = readFile(path);
  const long lines = std::count(text.begin(), text.end(), '\n');
  return lines > 0 ? lines - 1 : 0;
}

long csvRows(const std::string& csv) { return std::count(csv.begin(), csv.end(), '\n') - 1; }

struct Outcome {
  int signal = 0;  // the signal that ended it (SIGKILL), or 0
  int code = -1;   // exit code otherwise
  std::string err;
};

class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ab_resume_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> runArgs(const std::string& out, bool resume) const {
    const std::string ci = std::string(AB_SOURCE_DIR) + "/scenarios/ci.yaml";
    const std::string n = ab::test::e2eEpisodes("5");
    std::vector<std::string> args = {
        AB_TOOL, "run", ci, "-n", n, "-j", std::to_string(kJobs), "-o", (dir_ / out).string()};
    if (resume) args.push_back("--resume");
    return args;
  }

  // Runs the tool to its end with `extra_env` added to this process's environment.
  Outcome run(const std::vector<std::string>& args,
              const std::vector<std::string>& extra_env = {}) const {
    // The inherited environment without the test hook and without any variable extra_env sets:
    // getenv() returns the first match, so an inherited ASAN_OPTIONS would win over ours.
    const auto overridden = [&](const std::string& var) {
      const std::string name = var.substr(0, var.find('=') + 1);
      if (name == "AISLEBENCH_TEST_SIGNAL=") return true;
      for (const std::string& x : extra_env)
        if (x.rfind(name, 0) == 0) return true;
      return false;
    };
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e)
      if (!overridden(*e)) env.push_back(*e);
    env.insert(env.end(), extra_env.begin(), extra_env.end());
    std::vector<char*> argv, envp;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    for (const std::string& e : env) envp.push_back(const_cast<char*>(e.c_str()));
    argv.push_back(nullptr);
    envp.push_back(nullptr);
    const fs::path err = dir_ / "stderr.txt";
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, STDERR_FILENO);
      ::execve(argv[0], argv.data(), envp.data());
      ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    Outcome o;
    o.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    o.err = readFile(err);
    return o;
  }

  // The uninterrupted run's CSV.
  std::string reference() {
    const Outcome ref = run(runArgs("ref.csv", false));
    EXPECT_EQ(ref.code, 0) << ref.err;
    return readFile(dir_ / "ref.csv");
  }

  // The environment that starts a thread before main with signals unblocked, logging there.
  std::vector<std::string> foreignThreadEnv() const {
    const char* asan = std::getenv("ASAN_OPTIONS");
    return {std::string("LD_PRELOAD=") + AB_FOREIGN_THREAD_PRELOAD,
            "AB_FOREIGN_THREAD_LOG=" + (dir_ / "foreign.log").string(),
            // Under AddressSanitizer the preload comes before its runtime; that is intended.
            std::string("ASAN_OPTIONS=") + (asan ? std::string(asan) + ":" : "") +
                "verify_asan_link_order=0"};
  }

  fs::path dir_;
};

// What a stop by `sig` must leave: exit 128 + sig, the resume command, the journal, no CSV.
void expectStopped(const Outcome& o, int sig, const fs::path& out) {
  EXPECT_EQ(o.signal, 0) << "killed by signal " << o.signal << "\n" << o.err;
  EXPECT_EQ(o.code, 128 + sig) << o.err;
  EXPECT_NE(o.err.find("Resume with: "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find(" --resume\n"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out)) << "no partial CSV after a stop";
  EXPECT_TRUE(fs::exists(out.string() + ".journal"));
}

TEST_F(Resume, KilledAndStoppedRunsResumeToTheUninterruptedBytes) {
  const std::string expected = reference();
  ASSERT_GT(expected.size(), 100u);
  const long total = csvRows(expected);

  ab::Rng rng(20240607, ab::Stream::Stack);  // the interruption points: seeded, so they replay
  int stops = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const std::string out = "trial" + std::to_string(trial) + ".csv";
    // Up to three interruptions per trial (SIGKILL, SIGINT, SIGTERM in turn), then a clean
    // resume. Each comes after a row this invocation journals, while at least kJobs rows remain
    // unstarted, so it always lands inside the batch.
    for (int k = 0; k < 3; ++k) {
      const long remaining = total - journalRows(dir_ / (out + ".journal"));
      if (remaining - kJobs < 1) break;
      const long after =
          1 + static_cast<long>(rng.uniform(0.0, 1.0) * static_cast<double>(remaining - kJobs));
      const int sig = std::vector<int>{SIGKILL, SIGINT, SIGTERM}[(trial + k) % 3];
      const std::string name = sig == SIGKILL ? "KILL" : sig == SIGINT ? "INT" : "TERM";
      const std::string hook =
          "AISLEBENCH_TEST_SIGNAL=" + std::to_string(std::min(after, remaining - kJobs)) + ":" +
          name;
      const Outcome o = run(runArgs(out, k > 0), {hook});
      if (sig == SIGKILL) {
        EXPECT_EQ(o.signal, SIGKILL) << hook << "\n" << o.err;
      } else {
        expectStopped(o, sig, dir_ / out);
        ++stops;
      }
    }
    const Outcome done = run(runArgs(out, true));
    ASSERT_EQ(done.code, 0) << done.err;
    EXPECT_EQ(readFile(dir_ / out), expected) << "trial " << trial;
    EXPECT_FALSE(fs::exists(dir_ / (out + ".journal"))) << "journal removed when complete";
    // Resuming a finished output is a no-op with the same exit code.
    const Outcome again = run(runArgs(out, true));
    EXPECT_EQ(again.code, 0) << again.err;
    EXPECT_NE(again.err.find("already complete"), std::string::npos) << again.err;
  }
  EXPECT_GT(stops, 0) << "too few rows for a graceful stop; raise AB_E2E_EPISODES";
}

TEST_F(Resume, ASecondSignalAbandonsTheRunningEpisodesAndSaysHowToResume) {
  const Outcome o = run(runArgs("twice.csv", false), {"AISLEBENCH_TEST_SIGNAL=1:INT:INT"});
  expectStopped(o, SIGINT, dir_ / "twice.csv");
  EXPECT_NE(o.err.find("abandoning the running episodes"), std::string::npos) << o.err;
  EXPECT_GE(journalRows(dir_ / "twice.csv.journal"), 1);
  const Outcome done = run(runArgs("twice.csv", true));
  EXPECT_EQ(done.code, 0) << done.err;
  EXPECT_NE(done.err.find("resuming: "), std::string::npos) << done.err;
}

// The case a multi-threaded OpenBLAS creates: a thread started before main that does not block
// SIGINT, so the kernel hands it every Ctrl-C. Both the first and the second signal must still
// reach the runner, and the resumed CSV must equal the uninterrupted one.
TEST_F(Resume, CtrlCLandingOnAThreadStartedBeforeMainStillStopsGracefully) {
  const std::string expected = reference();
  const std::vector<std::string> env = foreignThreadEnv();
  std::vector<std::string> once = env, twice = env;
  once.push_back("AISLEBENCH_TEST_SIGNAL=1:INT");
  twice.push_back("AISLEBENCH_TEST_SIGNAL=1:TERM:INT");

  const Outcome first = run(runArgs("foreign.csv", false), once);
  expectStopped(first, SIGINT, dir_ / "foreign.csv");
  EXPECT_NE(readFile(dir_ / "foreign.log").find("foreign thread handled a signal"),
            std::string::npos)
      << "the signal did not land on the preloaded thread, so this test shows nothing";

  if (csvRows(expected) - journalRows(dir_ / "foreign.csv.journal") > kJobs) {
    const Outcome second = run(runArgs("foreign.csv", true), twice);
    expectStopped(second, SIGINT, dir_ / "foreign.csv");  // the second signal decides the code
    EXPECT_NE(second.err.find("abandoning the running episodes"), std::string::npos) << second.err;
  }
  const Outcome done = run(runArgs("foreign.csv", true), env);
  ASSERT_EQ(done.code, 0) << done.err;
  EXPECT_EQ(readFile(dir_ / "foreign.csv"), expected);
}

TEST_F(Resume, RefusesAJournalOfAnotherBatch) {
  const Outcome killed = run(runArgs("other.csv", false), {"AISLEBENCH_TEST_SIGNAL=1:KILL"});
  ASSERT_EQ(killed.signal, SIGKILL) << killed.err;
  ASSERT_GE(journalRows(dir_ / "other.csv.journal"), 1);
  std::vector<std::string> changed = runArgs("other.csv", true);
  changed.insert(changed.end() - 3, {"--set", "robot.sway.enabled=false"});
  const Outcome refused = run(changed);
  EXPECT_EQ(refused.code, 2) << refused.err;
  EXPECT_NE(refused.err.find("another batch"), std::string::npos) << refused.err;
}

TEST_F(Resume, AMalformedTestSignalHookIsBadInput) {
  const Outcome o = run(runArgs("bad.csv", false), {"AISLEBENCH_TEST_SIGNAL=0:INT"});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("AISLEBENCH_TEST_SIGNAL"), std::string::npos) << o.err;
}

}  // namespace
