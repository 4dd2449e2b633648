// The isolated worker's set-up and its loop; see worker_process.hpp.
#include "batch/runner/worker_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <functional>
#include <memory>
#include <new>

#include "batch/runner/worker_protocol.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

// The one piece of process-wide state: operator new's handler receives nothing, so the page it
// marks must be found through a global. Set once per worker process, before any user code runs.
std::atomic<Breadcrumbs*> g_crumbs{nullptr};

void outOfMemory() {
  if (Breadcrumbs* crumbs = g_crumbs.load()) crumbs->markOutOfMemory();
  _exit(kWorkerOutOfMemoryExit);
}

}  // namespace

std::string workerSetupText(const WorkerSetup& setup) {
  return std::to_string(setup.parent_pid) + "," + std::to_string(setup.memory_limit_bytes);
}

WorkerSetup parseWorkerSetup(const std::string& text) {
  WorkerSetup setup;
  unsigned long long memory = 0;
  int used = 0;
  if (std::sscanf(text.c_str(), "%ld,%llu%n", &setup.parent_pid, &memory, &used) != 2 ||
      used != static_cast<int>(text.size()) || setup.parent_pid <= 0)
    throw InputError("--isolated-worker", 0, "", "malformed worker set-up '" + text + "'");
  setup.memory_limit_bytes = memory;
  return setup;
}

WorkerProcess::WorkerProcess(const WorkerSetup& setup)
    : crumbs_([&] {
        // Dies with the parent, whatever kills it (SIGKILL included); if the parent died before
        // this line, the worker's parent is already another process.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != static_cast<pid_t>(setup.parent_pid)) _exit(1);
        // Programs the episode starts (a Webots controller) must not hold the channel open.
        fcntl(kWorkerChannelFd, F_SETFD, FD_CLOEXEC);
        fcntl(kWorkerCrumbsFd, F_SETFD, FD_CLOEXEC);
        return Breadcrumbs::attach(kWorkerCrumbsFd);
      }()) {
  crumbs_.set(&Breadcrumbs::ownCode());
  if (setup.memory_limit_bytes > 0) {
    // RLIMIT_DATA counts the heap and private writable mappings, what an allocation takes;
    // unlike RLIMIT_AS it leaves the address space of shared libraries and reservations alone.
    const rlimit limit{setup.memory_limit_bytes, setup.memory_limit_bytes};
    setrlimit(RLIMIT_DATA, &limit);
  }
  g_crumbs = &crumbs_;
  std::set_new_handler(outOfMemory);
}

WorkerProcess::~WorkerProcess() {
  std::set_new_handler(nullptr);
  g_crumbs = nullptr;
}

int WorkerProcess::serve(const ScenarioSet& set, const EpisodeFn& episode,
                         const TraceSink& trace_sink, bool require_finite) {
  // One set of resources (the camera's GL context, the reach analyses) for every row it runs.
  // The batch's reach analyses through the parent: each key is computed by one worker only.
  const auto fetch = [](const std::string& key, const std::function<int()>& compute) {
    if (!sendFrame(kWorkerChannelFd, reachQueryPayload(key))) return compute();
    const std::optional<std::string> answer = receiveFrame(kWorkerChannelFd);
    if (const std::optional<int> count = answer ? parseReachAnswer(*answer) : std::nullopt)
      return *count;
    const int count = compute();  // "C": this worker computes it
    (void)sendFrame(kWorkerChannelFd, reachComputedPayload(count));
    return count;
  };
  WorkerResources resources(std::make_shared<ReachCache>(fetch));
  if (!sendFrame(kWorkerChannelFd, kHelloPayload)) return 0;
  for (;;) {
    const std::optional<std::string> task = receiveFrame(kWorkerChannelFd);
    if (!task) return 0;  // the parent has no more work (or is gone)
    const std::optional<RowRef> ref = parseTaskPayload(*task);
    if (!ref || ref->config >= static_cast<int>(set.configs.size())) return 2;
    crumbs_.set(&Breadcrumbs::ownCode());
    const EpisodeRow row = runRow(set, *ref, episode, trace_sink, require_finite, &resources);
    if (!sendFrame(kWorkerChannelFd, rowPayload(row))) return 0;
  }
}

}  // namespace ab
