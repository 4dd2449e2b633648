// The isolated batch: the rows run in worker processes (forked from a fork server that holds
// the loaded scenario, or the tool started again as a worker with the batch's own arguments), so
// user code that crashes, aborts, exits, hangs or exhausts its memory costs its own episode an
// error row, never the batch. The parent keeps up to -j workers busy, hands each a row at a
// time, restarts a worker that died, kills one whose episode passed its wall-clock limit, and
// returns the rows in plan order as runBatch does.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "batch/runner/batch_runner.hpp"

namespace ab {

class ForkServer;

struct IsolationOptions {
  // Where the workers come from when set (it outlives the batch); else they are started from
  // worker_argv.
  ForkServer* fork_server = nullptr;
  // The worker's argv (argv[0] is only its name: the pool starts /proc/self/exe), which must
  // carry the hidden --isolated-worker option; `{setup}` in it is replaced by the worker's
  // set-up text (parent pid, memory limit).
  std::vector<std::string> worker_argv;
  std::uint64_t memory_limit_bytes = 0;  // per worker; 0 = none
  // The wall-clock limit of an episode of each config, in seconds (<= 0: none).
  std::vector<double> wall_limit_s;
  // After a stop (SIGINT/SIGTERM), how long running episodes may still finish before their
  // workers are killed and their rows left to --resume.
  double stop_grace_s = 10.0;
};

// As runBatch (the same selection, done_rows, stop, row_sink, progress and result), with the
// rows run in workers. options.trace_sink is not called: workers write their own traces.
BatchResult runIsolatedBatch(const ScenarioSet& set, const BatchOptions& options,
                             const IsolationOptions& isolation);

// The row message of a worker that died while running `label`, from its wait status, e.g.
// "worker killed by SIGSEGV in controller 'crashy'". Deterministic: no pid, no time.
std::string workerDeathMessage(int wait_status, bool out_of_memory,
                               std::uint64_t memory_limit_bytes, const std::string& label);

// "wall-clock limit exceeded (60 s) in controller 'crashy'"
std::string wallLimitMessage(double limit_s, const std::string& label);

}  // namespace ab
