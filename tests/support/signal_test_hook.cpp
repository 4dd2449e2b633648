// The AISLEBENCH_TEST_SIGNAL hook; see signal_test_hook.hpp.
#include "tests/support/signal_test_hook.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "robot/api/input_error.hpp"
#include "tool/row_sink_hook.hpp"

namespace ab {
namespace {

constexpr const char* kVariable = "AISLEBENCH_TEST_SIGNAL";

struct HookPlan {
  long after_rows = 0;
  std::vector<int> signals;
};

int signalNamed(const std::string& name, const std::string& value) {
  if (name == "INT") return SIGINT;
  if (name == "TERM") return SIGTERM;
  if (name == "KILL") return SIGKILL;
  throw InputError(kVariable, 0, "",
                   "expected N:SIG[:SIG] with SIG one of INT, TERM, KILL, got '" + value + "'");
}

HookPlan parsePlan(const std::string& value) {
  std::vector<std::string> parts;
  std::stringstream in(value);
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  HookPlan plan;
  char* end = nullptr;
  if (parts.size() < 2 || parts.size() > 3 || parts[0].empty() ||
      (plan.after_rows = std::strtol(parts[0].c_str(), &end, 10)) < 1 || *end != '\0')
    throw InputError(kVariable, 0, "",
                     "expected N:SIG[:SIG] with N >= 1 rows, got '" + value + "'");
  for (std::size_t i = 1; i < parts.size(); ++i)
    plan.signals.push_back(signalNamed(parts[i], value));
  return plan;
}

// Waits for the watcher to raise the stop flag. The bound only turns a broken signal path into
// a clear failure instead of a hang; a working one raises the flag within microseconds.
void awaitStop(const std::atomic<bool>& stop) {
  for (int i = 0; i < 60'000 && !stop; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!stop) {
    static const char text[] = "aislebench: test hook: the signal never reached the runner\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, text, sizeof text - 1);
    _exit(99);
  }
}

}  // namespace

RowSink withSignalTestHook(RowSink sink, const std::atomic<bool>& stop) {
  const char* value = std::getenv(kVariable);
  if (value == nullptr) return sink;
  const HookPlan plan = parsePlan(value);
  auto rows = std::make_shared<std::atomic<long>>(0);
  return [sink = std::move(sink), &stop, plan, rows](const EpisodeRow& row) {
    if (sink) sink(row);
    const long n = ++*rows;
    if (n < plan.after_rows) return;
    if (n == plan.after_rows) {
      // kill(getpid()), not raise(): raise() targets this thread, which blocks the signal, so
      // only a process-directed signal takes the path a terminal's Ctrl-C takes.
      ::kill(::getpid(), plan.signals[0]);
      awaitStop(stop);
      if (plan.signals.size() > 1) {
        ::kill(::getpid(), plan.signals[1]);
        for (;;) ::pause();  // the watcher ends the process
      }
      return;
    }
    awaitStop(stop);
  };
}

}  // namespace ab

// The test build of the tool (aislebench_test_hooks) wraps run's row sink with the hook.
namespace {
const bool kInstalled = (ab::cli::test_row_sink_wrapper = &ab::withSignalTestHook, true);
}  // namespace
