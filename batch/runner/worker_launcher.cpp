// Starting, killing and collecting isolated workers; see worker_launcher.hpp.
#include "batch/runner/worker_launcher.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "batch/runner/fork_server.hpp"
#include "batch/runner/worker_process.hpp"
#include "batch/runner/worker_protocol.hpp"

extern char** environ;

namespace ab {
namespace {

// The tool again, as a worker: /proc/self/exe with the worker's command line.
pid_t spawnWorker(const IsolationOptions& isolation, int channel_fd, int crumbs_fd) {
  WorkerSetup setup{static_cast<long>(getpid()), isolation.memory_limit_bytes};
  std::vector<std::string> args = isolation.worker_argv;
  for (std::string& a : args)
    if (a == "{setup}") a = workerSetupText(setup);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, channel_fd, kWorkerChannelFd);
  posix_spawn_file_actions_adddup2(&actions, crumbs_fd, kWorkerCrumbsFd);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // The parent takes SIGINT/SIGTERM (a terminal's Ctrl-C reaches the workers too): the
  // workers keep them blocked and finish or are killed as the parent decides.
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &mask);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error(std::string("cannot start a worker: ") + std::strerror(rc));
  return pid;
}

}  // namespace

pid_t WorkerLauncher::start(int channel_fd, int crumbs_fd) const {
  if (isolation_.fork_server)
    return isolation_.fork_server->fork(channel_fd, crumbs_fd, isolation_.memory_limit_bytes);
  return spawnWorker(isolation_, channel_fd, crumbs_fd);
}

void WorkerLauncher::kill(pid_t pid) const {
  // A pid stays its worker's until the worker is collected: the tool's own child by the tool
  // (below), a forked one by the server, which therefore does the killing.
  if (isolation_.fork_server)
    isolation_.fork_server->kill(pid);
  else
    ::kill(pid, SIGKILL);
}

int WorkerLauncher::collect(pid_t pid) const {
  if (isolation_.fork_server) return isolation_.fork_server->wait(pid);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

}  // namespace ab
