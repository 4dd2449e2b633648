// A hook for the end-to-end signal tests, built into the tool's test build only
// (aislebench_test_hooks): when AISLEBENCH_TEST_SIGNAL is set, `run` sends
// signals to its own process at a point defined by work (right after its N-th journalled row)
// rather than by time, so a test gets the same verdict on a fast, slow or loaded machine.
//   AISLEBENCH_TEST_SIGNAL=N:SIG[:SIG]   SIG is INT, TERM or KILL
// After the first INT/TERM every row that finishes waits until the runner's stop flag is up, so
// the batch is certain to be interrupted if at least N + jobs rows remain; a second SIG is sent
// once the flag is up (the "Ctrl-C twice" path). Unset, the sink is returned unchanged.
#pragma once

#include <atomic>

#include "batch/runner/batch_runner.hpp"

namespace ab {

// Wraps `sink` with the hook. Throws InputError naming the variable when its value is malformed.
RowSink withSignalTestHook(RowSink sink, const std::atomic<bool>& stop);

}  // namespace ab
