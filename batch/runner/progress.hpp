// Batch progress on stderr (episodes done/total, rate, ETA), redrawn in place, only when stderr
// is a terminal: logs and CI output stay clean, and nothing of it reaches a result file.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>

namespace ab {

class ProgressMeter {
 public:
  // enabled = false makes every call a no-op; stderrIsTerminal() is the usual choice.
  ProgressMeter(std::size_t total, bool enabled);
  ProgressMeter(const ProgressMeter&) = delete;
  ProgressMeter& operator=(const ProgressMeter&) = delete;

  // Thread-safe; redraws at most ten times a second, and always for the last row.
  void update(std::size_t done);
  // Ends the progress line so later messages start on a fresh line.
  void finish();

  static bool stderrIsTerminal();

 private:
  using Clock = std::chrono::steady_clock;
  void draw(std::size_t done, Clock::time_point now);

  std::size_t total_;
  bool enabled_;
  bool drawn_ = false;
  std::size_t shown_ = 0;
  Clock::time_point start_;
  Clock::time_point last_draw_;
  std::mutex mutex_;
};

}  // namespace ab
