// The signal watcher thread and the handler that forwards to it; see stop_signals.hpp.
#include "batch/runner/stop_signals.hpp"

#include <pthread.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace ab {
namespace {

// The one piece of process-wide state: a signal handler receives nothing but the signal number,
// so the watcher it forwards to must be found through a global. Set only while a StopOnSignals
// lives; a lock-free atomic, so reading it inside the handler is async-signal-safe.
std::atomic<pthread_t> g_watcher{};
std::atomic<bool> g_installed{false};
static_assert(std::atomic<pthread_t>::is_always_lock_free);

sigset_t stopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

// Runs on a thread that does not block the signal (one a library started before main). It
// makes the signal pending on the watcher thread, which blocks it and takes it in sigtimedwait;
// pthread_kill is async-signal-safe (POSIX.1-2008 TC2). errno is preserved for the interrupted
// code.
extern "C" void forwardToWatcher(int sig) {
  const int saved_errno = errno;
  pthread_kill(g_watcher.load(), sig);
  errno = saved_errno;
}

void say(const std::string& text) {
  // write(), not iostreams: the main thread may be printing progress at the same time.
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, text.data(), text.size());
}

}  // namespace

StopOnSignals::StopOnSignals(std::string abandon_note, std::string running_note)
    : abandon_note_(std::move(abandon_note)), running_note_(std::move(running_note)) {
  if (g_installed.exchange(true)) throw std::logic_error("StopOnSignals: one at a time");
  const sigset_t set = stopSignals();
  pthread_sigmask(SIG_BLOCK, &set, &old_mask_);
  watcher_ = std::thread([this] { watch(); });
  g_watcher = watcher_.native_handle();
  struct sigaction forward {};
  forward.sa_handler = forwardToWatcher;
  sigfillset(&forward.sa_mask);   // one forward at a time per thread
  forward.sa_flags = SA_RESTART;  // the foreign thread's system calls carry on
  sigaction(SIGINT, &forward, &old_int_);
  sigaction(SIGTERM, &forward, &old_term_);
}

StopOnSignals::~StopOnSignals() {
  // The handlers go first, while the watcher they forward to still runs.
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  finished_ = true;
  watcher_.join();
  pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
  g_installed = false;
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
      say("\naislebench: stopping: no new episodes start; " + running_note_ +
          " (signal again to abandon them)\n");
      continue;
    }
    // Every finished row is already in the journal, one whole record each.
    say("\naislebench: abandoning the running episodes; the finished rows are saved in the "
        "journal\n" +
        abandon_note_);
    _exit(128 + sig);
  }
}

}  // namespace ab
