// A point where a build of the tool made for tests wraps `run`'s row sink: the signal tests'
// build (tests/support/signal_test_hook.cpp) sets it before main to signal the run after its
// N-th row. The shipped tool sets none, so its rows go straight to the sink.
#pragma once

#include <atomic>

#include "batch/runner/batch_runner.hpp"

namespace ab::cli {

using RowSinkWrapper = RowSink (*)(RowSink sink, const std::atomic<bool>& stop);

// nullptr unless a test build set it (a static initialiser, before main and any thread).
extern RowSinkWrapper test_row_sink_wrapper;

}  // namespace ab::cli
