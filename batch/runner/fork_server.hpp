// The isolated batch's fork server: a process forked from the tool once the scenario and its
// plugins are loaded, while the tool still runs a single thread, that forks each worker from
// that prepared state (copy-on-write) instead of the tool being started afresh for every worker
// (exec: loading and binding its shared libraries, parsing the scenario, loading the plugins).
// Nothing runs in the server after its fork, so every worker, a replacement after a crash as
// well as the first, starts in the same state. The workers are the server's children: it kills
// them when asked and reports each one's end (its wait status), which the tool waits for here.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "batch/runner/worker_process.hpp"

namespace ab {

class ForkServer {
 public:
  // A worker's life, run in the forked worker with its channel at kWorkerChannelFd and its
  // breadcrumbs at kWorkerCrumbsFd, as a started worker finds them; returns its exit status.
  using WorkerMain = std::function<int(const WorkerSetup&)>;

  // Forks the server. Null when this process already runs more than one thread: a fork copies
  // only the calling thread, so a lock another thread holds would stay taken in every copy
  // (the pool then starts its workers by exec).
  static std::unique_ptr<ForkServer> start(WorkerMain main);
  // Closes the server's socket: it kills any worker still running and exits; collected here.
  ~ForkServer();
  ForkServer(const ForkServer&) = delete;
  ForkServer& operator=(const ForkServer&) = delete;

  // A new worker with copies of these descriptors and this memory limit (0 = none); its pid.
  // Throws std::runtime_error when the server cannot fork or is gone.
  pid_t fork(int channel_fd, int crumbs_fd, std::uint64_t memory_limit_bytes);
  // SIGKILL to worker `pid` unless it has already ended (the server, its parent, checks: a pid
  // it has collected may belong to another process by now).
  void kill(pid_t pid);
  // Blocks until worker `pid` has ended; its wait status as waitpid gives it.
  int wait(pid_t pid);

 private:
  ForkServer(pid_t pid, int fd) : pid_(pid), fd_(fd) {}
  void request(const std::string& text, const int* fds, int fd_count);
  // The server's next report; an end report is kept in ended_ and returns "".
  std::string report();

  pid_t pid_;
  int fd_;
  std::map<pid_t, int> ended_;  // wait statuses reported and not yet waited for
};

}  // namespace ab
