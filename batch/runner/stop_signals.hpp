// Graceful stop on SIGINT / SIGTERM for a running batch, whichever thread the kernel hands the
// signal to. The signals are blocked in the constructing thread (and so in the TBB workers it
// starts later) and taken by one watcher thread with sigtimedwait, which only raises a flag the
// runner reads. Threads that libraries started before main (OpenBLAS starts its workers from a
// shared-library constructor) do not block them; for those a handler forwards the signal to the
// watcher, so a Ctrl-C behaves the same wherever it lands. The first signal prints what happens
// to the episodes in flight (`running_note`); a second abandons them at once and prints
// `abandon_note` (the command that resumes the run).
#pragma once

#include <atomic>
#include <csignal>
#include <string>
#include <thread>

namespace ab {

// What the first signal says of an in-process batch's running episodes.
inline constexpr const char* kRunningFinishNote = "the running ones finish and are saved";

class StopOnSignals {
 public:
  // Blocks SIGINT and SIGTERM in the calling thread and installs the forwarding handler until
  // destruction. At most one instance may live at a time (the handler needs to find it).
  explicit StopOnSignals(std::string abandon_note = {},
                         std::string running_note = kRunningFinishNote);
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  const std::atomic<bool>& flag() const { return stop_; }
  // The signal that asked to stop, or 0.
  int signal() const { return signal_.load(); }

 private:
  void watch();

  std::string abandon_note_;
  std::string running_note_;
  std::atomic<bool> stop_{false};
  std::atomic<int> signal_{0};
  std::atomic<bool> finished_{false};
  sigset_t old_mask_{};
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  std::thread watcher_;
};

}  // namespace ab
