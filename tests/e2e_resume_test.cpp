// End-to-end fault test of the built tool (AB_TOOL): a batch killed by SIGKILL or stopped by
// SIGINT at seeded random moments, several times over, then `run --resume`d, must end with a CSV
// byte-identical to an uninterrupted run; SIGINT exits 130 and says how to resume.
// AB_E2E_EPISODES, when set, replaces the 5 episodes per configuration.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/rng/rng.hpp"
#include "e2e_episode_count.hpp"

namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Outcome {
  bool signalled = false;  // ended by a signal (SIGKILL, or SIGINT before the watcher was up)
  int code = -1;           // exit code otherwise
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
        AB_TOOL, "run", ci, "-n", n, "-j", "2", "-o", (dir_ / out).string()};
    if (resume) args.push_back("--resume");
    return args;
  }

  // Starts the tool; after `delay` (if set) sends `sig`; waits for it to end.
  Outcome run(const std::vector<std::string>& args, std::chrono::microseconds delay = {},
              int sig = 0) const {
    const fs::path err = dir_ / "stderr.txt";
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, STDERR_FILENO);
      std::vector<char*> argv;
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    if (sig != 0) {
      std::this_thread::sleep_for(delay);
      ::kill(pid, sig);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    Outcome o;
    o.signalled = WIFSIGNALED(status);
    o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    o.err = readFile(err);
    return o;
  }

  fs::path dir_;
};

TEST_F(Resume, KilledAndStoppedRunsResumeToTheUninterruptedBytes) {
  const auto start = std::chrono::steady_clock::now();
  const Outcome ref = run(runArgs("ref.csv", false));
  ASSERT_EQ(ref.code, 0) << ref.err;
  const auto full_us = std::chrono::duration_cast<std::chrono::microseconds>(
      std::chrono::steady_clock::now() - start);
  const std::string expected = readFile(dir_ / "ref.csv");
  ASSERT_GT(expected.size(), 100u);

  ab::Rng rng(20240607, ab::Stream::Stack);  // the kill moments: seeded, so a failure replays
  int stopped_by_sigint = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const std::string out = "trial" + std::to_string(trial) + ".csv";
    // Up to three interruptions per trial, alternating SIGKILL and SIGINT, then a clean resume.
    for (int k = 0; k < 3; ++k) {
      const int sig = (trial + k) % 2 == 0 ? SIGKILL : SIGINT;
      const auto delay = std::chrono::microseconds(
          static_cast<long>(rng.uniform(0.05, 0.9) * static_cast<double>(full_us.count())));
      const Outcome o = run(runArgs(out, k > 0), delay, sig);
      if (!o.signalled && o.code == 0) break;  // finished before the signal came
      if (sig == SIGINT && !o.signalled) {
        ++stopped_by_sigint;
        EXPECT_EQ(o.code, 130) << o.err;
        EXPECT_NE(o.err.find("--resume"), std::string::npos) << o.err;
        EXPECT_FALSE(fs::exists(dir_ / out)) << "no partial CSV after SIGINT";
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
  EXPECT_GT(stopped_by_sigint, 0) << "no SIGINT landed while the batch ran";
}

TEST_F(Resume, RefusesAJournalOfAnotherBatch) {
  std::vector<std::string> first = runArgs("other.csv", false);
  const Outcome stopped = run(first, std::chrono::milliseconds(1), SIGKILL);
  ASSERT_TRUE(stopped.signalled);
  std::ofstream(dir_ / "other.csv.journal", std::ios::app);  // exists even if killed very early
  if (readFile(dir_ / "other.csv.journal").empty()) {
    // Killed before the journal header: make a journal of a different batch by hand.
    std::ofstream(dir_ / "other.csv.journal") << "aislebench-journal v1 0000000000000000\n";
  }
  std::vector<std::string> changed = runArgs("other.csv", true);
  changed.insert(changed.end() - 3, {"--set", "robot.sway.enabled=false"});
  const Outcome refused = run(changed);
  EXPECT_EQ(refused.code, 2) << refused.err;
  EXPECT_NE(refused.err.find("another batch"), std::string::npos) << refused.err;
}

}  // namespace
