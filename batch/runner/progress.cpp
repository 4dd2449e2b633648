// Progress display on a terminal's stderr; see progress.hpp. Wall clock is fine here: the
// display never feeds back into results.
#include "batch/runner/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace ab {

ProgressMeter::ProgressMeter(std::size_t total, bool enabled)
    : total_(total), enabled_(enabled), start_(Clock::now()), last_draw_(start_) {}

bool ProgressMeter::stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

void ProgressMeter::update(std::size_t done) {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  if (done <= shown_) return;  // an older count arriving late from another worker
  const Clock::time_point now = Clock::now();
  if (done < total_ && drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  draw(done, now);
}

void ProgressMeter::draw(std::size_t done, Clock::time_point now) {
  shown_ = done;
  drawn_ = true;
  last_draw_ = now;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed_s > 0.0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double eta_s = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
  // "\r" + clear-to-end-of-line redraws the same terminal line.
  std::fprintf(stderr, "\r\033[K%zu/%zu episodes  %.1f ep/s  ETA %.0f s", done, total_, rate,
               eta_s);
  std::fflush(stderr);
}

void ProgressMeter::finish() {
  if (!enabled_) return;
  const std::lock_guard lock(mutex_);
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace ab
