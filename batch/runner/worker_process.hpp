// The worker side of an isolated batch: a copy of the tool forked from the batch's fork server
// with the scenario loaded, or the tool started again with the batch's own arguments. It ties
// its life to its parent's, keeps its breadcrumbs, limits its memory, then runs the episodes the
// pool sends, one at a time, and hands back each row.
#pragma once

#include <cstdint>
#include <string>

#include "batch/plugins/breadcrumbs.hpp"
#include "batch/runner/batch_runner.hpp"

namespace ab {

// What a worker is told: by the fork server when forked, else on its command line (the hidden
// --isolated-worker value).
struct WorkerSetup {
  long parent_pid = 0;                   // the process that started or forked the worker
  std::uint64_t memory_limit_bytes = 0;  // 0 = no limit
};
std::string workerSetupText(const WorkerSetup& setup);
// Throws InputError for a malformed value.
WorkerSetup parseWorkerSetup(const std::string& text);

class WorkerProcess {
 public:
  // First thing in the worker, before any user code runs (in a started worker, before any is
  // even loaded): dies with its parent (the pool, or the fork server), maps the breadcrumbs,
  // sets the memory limit and a new-handler that records an exhausted limit and exits with
  // kWorkerOutOfMemoryExit.
  explicit WorkerProcess(const WorkerSetup& setup);
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;
  ~WorkerProcess();

  Breadcrumbs& crumbs() { return crumbs_; }

  // Runs the rows the parent asks for until it closes the channel; returns the exit status.
  int serve(const ScenarioSet& set, const EpisodeFn& episode, const TraceSink& trace_sink,
            bool require_finite);

 private:
  Breadcrumbs crumbs_;
};

}  // namespace ab
