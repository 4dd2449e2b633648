// The signal watcher thread; see stop_signals.hpp.
#include "core/batch/stop_signals.hpp"

#include <pthread.h>
#include <unistd.h>

#include <cstring>
#include <ctime>

namespace ab {
namespace {

sigset_t stopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

void say(const char* text) {
  // write(), not iostreams: the main thread may be printing progress at the same time.
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, text, std::strlen(text));
}

}  // namespace

StopOnSignals::StopOnSignals() {
  const sigset_t set = stopSignals();
  pthread_sigmask(SIG_BLOCK, &set, &old_mask_);
  watcher_ = std::thread([this] { watch(); });
}

StopOnSignals::~StopOnSignals() {
  finished_ = true;
  watcher_.join();
  pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
}

void StopOnSignals::watch() {
  const sigset_t set = stopSignals();
  // Polling every 100 ms lets the destructor end the thread without sending it a signal.
  const timespec tick{0, 100'000'000};
  while (!finished_) {
    const int sig = sigtimedwait(&set, nullptr, &tick);
    if (sig <= 0) continue;
    if (!stop_) {
      signal_ = sig;
      stop_ = true;
      say("\naislebench: stopping: no new episodes start; the running ones finish and are saved "
          "(signal again to abandon them)\n");
      continue;
    }
    // Every finished row is already in the journal, one whole record each.
    say("\naislebench: abandoning the running episodes; finished rows are saved in the journal\n");
    _exit(128 + sig);
  }
}

}  // namespace ab
