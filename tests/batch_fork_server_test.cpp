// The fork server: every worker, a replacement after a crash too, starts in the state the
// server was forked with, whatever the tool or an earlier worker changed since; it finds its
// channel and breadcrumbs where a started worker does and is told its parent and memory limit;
// its end (exit status or signal) reaches the tool, a kill reaches it, and none outlives the
// server. A process that already runs a second thread gets no server.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "batch/plugins/breadcrumbs.hpp"
#include "batch/runner/fork_server.hpp"
#include "batch/runner/worker_protocol.hpp"

namespace ab {
namespace {

// The tool's side of one worker: its socket and breadcrumbs.
struct Slot {
  Slot() : crumbs(Breadcrumbs::create()) {
    int sv[2];
    EXPECT_EQ(socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv), 0);
    mine = sv[0];
    theirs = sv[1];
  }
  ~Slot() {
    close(mine);
    if (theirs >= 0) close(theirs);
  }
  pid_t fork(ForkServer& server, std::uint64_t memory = 0) {
    const pid_t pid = server.fork(theirs, crumbs.fd(), memory);
    close(theirs);
    theirs = -1;
    return pid;
  }
  Breadcrumbs crumbs;
  int mine = -1;
  int theirs = -1;
};

TEST(ForkServer, EveryWorkerStartsInTheStateTheServerWasForkedWith) {
  int state = 1;
  std::string label = "robot program 'test'";
  auto server = ForkServer::start([&state, &label](const WorkerSetup&) {
    // Tells the state it found, changes it, then dies as a crash would.
    (void)sendFrame(kWorkerChannelFd, std::to_string(state));
    Breadcrumbs::attach(kWorkerCrumbsFd).set(&label);
    state = 3;
    signal(SIGSEGV, SIG_DFL);  // a sanitizer's handler would turn it into an abort
    raise(SIGSEGV);
    return 0;
  });
  ASSERT_NE(server, nullptr);
  state = 2;  // the tool's change after the server's fork
  for (int k = 0; k < 2; ++k) {
    Slot slot;
    const pid_t pid = slot.fork(*server);
    EXPECT_EQ(receiveFrame(slot.mine), std::optional<std::string>("1")) << "worker " << k;
    const int status = server->wait(pid);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), SIGSEGV);
    EXPECT_EQ(slot.crumbs.label(), label);
  }
}

TEST(ForkServer, AWorkerIsToldItsParentAndMemoryLimitAndItsExitStatusComesBack) {
  auto server = ForkServer::start([](const WorkerSetup& setup) {
    const bool parent = setup.parent_pid == static_cast<long>(getppid());
    (void)sendFrame(kWorkerChannelFd,
                    std::to_string(parent) + " " + std::to_string(setup.memory_limit_bytes));
    return 7;
  });
  ASSERT_NE(server, nullptr);
  Slot slot;
  const pid_t pid = slot.fork(*server, 512u << 20);
  EXPECT_EQ(receiveFrame(slot.mine), std::optional<std::string>("1 536870912"));
  const int status = server->wait(pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7);
}

TEST(ForkServer, KillEndsARunningWorkerAndEndsReportedEarlierAreKept) {
  auto server = ForkServer::start([](const WorkerSetup&) {
    // Runs until the tool closes its end (or kills it), as a worker between rows does.
    return receiveFrame(kWorkerChannelFd) ? 1 : 0;
  });
  ASSERT_NE(server, nullptr);
  Slot first, second;
  const pid_t a = first.fork(*server);
  const pid_t b = second.fork(*server);
  shutdown(first.mine, SHUT_WR);  // `a` exits 0; its report may come while `b` is waited for
  server->kill(b);
  const int killed = server->wait(b);
  ASSERT_TRUE(WIFSIGNALED(killed));
  EXPECT_EQ(WTERMSIG(killed), SIGKILL);
  const int ended = server->wait(a);
  ASSERT_TRUE(WIFEXITED(ended));
  EXPECT_EQ(WEXITSTATUS(ended), 0);
}

TEST(ForkServer, NoWorkerOutlivesTheServer) {
  auto server = ForkServer::start([](const WorkerSetup&) {
    pause();
    return 0;
  });
  ASSERT_NE(server, nullptr);
  Slot slot;
  const pid_t pid = slot.fork(*server);
  EXPECT_EQ(::kill(pid, 0), 0);
  server.reset();  // the server kills and collects it before it exits
  EXPECT_EQ(::kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH);
}

TEST(ForkServer, AProcessRunningASecondThreadGetsNone) {
  std::promise<void> done;
  std::thread other([future = done.get_future()]() mutable { future.wait(); });
  EXPECT_EQ(ForkServer::start([](const WorkerSetup&) { return 0; }), nullptr);
  done.set_value();
  other.join();
  // A joined thread may still be listed for a moment while the kernel finishes its exit.
  std::unique_ptr<ForkServer> server;
  for (int k = 0; k < 1000 && !server; ++k) {
    server = ForkServer::start([](const WorkerSetup&) { return 0; });
    if (!server) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_NE(server, nullptr);
}

}  // namespace
}  // namespace ab
