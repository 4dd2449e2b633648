// Graceful stop on SIGINT / SIGTERM for a running batch: the signals are blocked in every thread
// and taken by one watcher thread with sigtimedwait, which only raises a flag the runner reads
// (no handler, no global state). A second signal abandons the rows in flight at once.
#pragma once

#include <atomic>
#include <csignal>
#include <thread>

namespace ab {

class StopOnSignals {
 public:
  // Blocks SIGINT and SIGTERM in the calling thread; threads it starts later (the TBB workers)
  // inherit the mask, so only the watcher ever takes them.
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  const std::atomic<bool>& flag() const { return stop_; }
  // The signal that asked to stop, or 0.
  int signal() const { return signal_.load(); }

 private:
  void watch();

  std::atomic<bool> stop_{false};
  std::atomic<int> signal_{0};
  std::atomic<bool> finished_{false};
  sigset_t old_mask_{};
  std::thread watcher_;
};

}  // namespace ab
