// How an isolated batch's worker process comes to be, is killed and is collected: forked from
// the batch's fork server when it has one (the prepared state, nothing to load), else the tool
// started afresh (exec) with the worker's command line, as its own child.
#pragma once

#include <sys/types.h>

#include "batch/runner/worker_pool.hpp"

namespace ab {

class WorkerLauncher {
 public:
  explicit WorkerLauncher(const IsolationOptions& isolation) : isolation_(isolation) {}

  // A running worker with `channel_fd` at kWorkerChannelFd and `crumbs_fd` at kWorkerCrumbsFd
  // (the caller keeps and closes its own descriptors); its pid. Throws std::runtime_error.
  pid_t start(int channel_fd, int crumbs_fd) const;
  // SIGKILL to a worker that may have ended already (it is not collected yet).
  void kill(pid_t pid) const;
  // Blocks until the worker has ended and is collected; its wait status.
  int collect(pid_t pid) const;

 private:
  const IsolationOptions& isolation_;
};

}  // namespace ab
