// StopOnSignals when the signal lands on a thread that existed before it was constructed and does
// not block SIGINT/SIGTERM (as a multi-threaded OpenBLAS's workers do): the flag still rises,
// a second signal exits 128 + signal with the abandon note, and destruction restores the old
// handlers and mask.
#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <thread>

#include "batch/runner/stop_signals.hpp"

namespace ab {
namespace {

// Starts a detached thread with every signal unblocked that idles for the rest of the process.
// While a StopOnSignals blocks the signals in all other threads, the kernel can deliver a
// process-directed SIGINT only to this one.
void startForeignThread() {
  sigset_t none;
  sigemptyset(&none);
  sigset_t old;
  pthread_sigmask(SIG_SETMASK, &none, &old);
  std::thread([] {
    for (;;) ::pause();
  }).detach();
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
}

void awaitFlag(const StopOnSignals& stop) {
  // No time limit: if the signal were lost the default action would end the process instead.
  while (!stop.flag()) std::this_thread::yield();
}

bool blocked(int sig) {
  sigset_t mask;
  pthread_sigmask(SIG_SETMASK, nullptr, &mask);
  return sigismember(&mask, sig) == 1;
}

TEST(BatchStopSignals, ASignalOnAForeignThreadRaisesTheFlag) {
  startForeignThread();
  const StopOnSignals stop;
  EXPECT_TRUE(blocked(SIGINT));
  EXPECT_FALSE(stop.flag());
  ::kill(::getpid(), SIGINT);
  awaitFlag(stop);
  EXPECT_EQ(stop.signal(), SIGINT);
}

TEST(BatchStopSignals, SigtermIsTakenTheSameWay) {
  startForeignThread();
  const StopOnSignals stop;
  ::kill(::getpid(), SIGTERM);
  awaitFlag(stop);
  EXPECT_EQ(stop.signal(), SIGTERM);
}

TEST(BatchStopSignals, ASecondSignalExitsWithTheResumeNote) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        startForeignThread();
        const StopOnSignals stop("Resume with: aislebench run x.yaml --resume\n");
        ::kill(::getpid(), SIGTERM);
        awaitFlag(stop);
        ::kill(::getpid(), SIGINT);
        for (;;) ::pause();  // the watcher ends the process
      },
      ::testing::ExitedWithCode(128 + SIGINT),
      "stopping: no new episodes start(.|\n)*abandoning the running episodes(.|\n)*"
      "Resume with: aislebench run x.yaml --resume");
}

TEST(BatchStopSignals, DestructionRestoresTheHandlersAndTheMask) {
  struct sigaction before {};
  sigaction(SIGINT, nullptr, &before);
  ASSERT_FALSE(blocked(SIGINT));
  {
    const StopOnSignals stop;
    struct sigaction during {};
    sigaction(SIGINT, nullptr, &during);
    EXPECT_NE(during.sa_handler, before.sa_handler);
  }
  struct sigaction after {};
  sigaction(SIGINT, nullptr, &after);
  EXPECT_EQ(after.sa_handler, before.sa_handler);
  EXPECT_FALSE(blocked(SIGINT));
  EXPECT_FALSE(blocked(SIGTERM));
}

TEST(BatchStopSignals, OnlyOneAtATime) {
  const StopOnSignals stop;
  EXPECT_THROW(StopOnSignals second, std::logic_error);
}

}  // namespace
}  // namespace ab
