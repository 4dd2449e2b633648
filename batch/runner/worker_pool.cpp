// The parent's side of an isolated batch: one poll loop over the workers' sockets; see
// worker_pool.hpp. Wall-clock time here only decides when to kill a worker (the watchdog, the
// stop grace); the message it writes names the configured limit, never a measured time.
#include "batch/runner/worker_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>

#include "batch/plugins/breadcrumbs.hpp"
#include "batch/runner/worker_launcher.hpp"
#include "batch/runner/worker_protocol.hpp"

namespace ab {
namespace {

using Clock = std::chrono::steady_clock;

std::string signalName(int sig) {
  if (const char* abbrev = sigabbrev_np(sig)) return std::string("SIG") + abbrev;
  return "signal " + std::to_string(sig);
}

std::string mebibytes(std::uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

std::string labelOrOwn(const std::string& label) {
  return label.empty() ? Breadcrumbs::ownCode() : label;
}

// A descriptor at 10 or above (so the dup2s into 3 and 4 cannot overwrite a source), closed on
// exec in the parent's other children.
int highFd(int fd) {
  const int high = fcntl(fd, F_DUPFD_CLOEXEC, 10);
  close(fd);
  if (high < 0) throw std::runtime_error("cannot duplicate a worker descriptor");
  return high;
}

struct Worker {
  explicit Worker(Breadcrumbs c) : crumbs(std::move(c)) {}
  pid_t pid = -1;
  int fd = -1;
  Breadcrumbs crumbs;
  FrameBuffer frames;
  std::optional<std::size_t> row;  // the plan index it is running
  Clock::time_point deadline = Clock::time_point::max();
  bool closed = false;    // no more work sent: it exits once its row is in
  bool ready = false;     // it has loaded the scenario (said hello): its row's clock runs
  double limit_s = 0;     // its row's wall-clock limit
  std::string computing;  // the reach key it was told to compute ("" = none)
};

// A reach analysis as the batch knows it: its count, or which worker computes it and which
// wait for it (indices into the pool's workers).
struct ReachState {
  std::optional<int> count;
  std::optional<std::size_t> computing;
  std::vector<std::size_t> waiting;
};

class Pool {
 public:
  Pool(const ScenarioSet& set, const BatchOptions& options, const IsolationOptions& isolation)
      : set_(set),
        options_(options),
        isolation_(isolation),
        launcher_(isolation),
        planned_(planRows(set, options)) {}

  BatchResult run() {
    const int jobs = options_.jobs == 0 ? defaultJobs() : options_.jobs;
    done_ = planned_.plan.size() - planned_.todo.size();
    const std::size_t n =
        std::min<std::size_t>(static_cast<std::size_t>(jobs), planned_.todo.size());
    workers_.reserve(n);
    for (std::size_t j = 0; j < n; ++j) {
      workers_.emplace_back(Breadcrumbs::create());
      start(workers_.back());
    }
    try {
      loop();
    } catch (...) {
      killAll();
      throw;
    }
    BatchResult result;
    result.not_run = planned_.todo.size() - finished_;
    for (std::optional<EpisodeRow>& slot : planned_.slots)
      if (slot) result.rows.push_back(std::move(*slot));
    return result;
  }

 private:
  bool stopped() const { return options_.stop && options_.stop->load(); }

  void start(Worker& w) {
    w.crumbs.clear();
    w.frames.clear();
    w.row.reset();
    w.closed = false;
    w.ready = false;
    w.computing.clear();
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
      throw std::runtime_error("cannot make a worker's socket");
    const int mine = highFd(sv[0]);
    const int theirs = highFd(sv[1]);
    pid_t pid = -1;
    try {
      pid = launcher_.start(theirs, w.crumbs.fd());
    } catch (...) {
      close(theirs);
      close(mine);
      throw;
    }
    close(theirs);
    w.pid = pid;
    w.fd = mine;
    assign(w);
  }

  // Hands `w` its next row, or tells it there is none (it then exits).
  void assign(Worker& w) {
    w.row.reset();
    w.deadline = Clock::time_point::max();
    if (w.closed) return;
    if (stopped() || next_ >= planned_.todo.size()) {
      shutdown(w.fd, SHUT_WR);
      w.closed = true;
      return;
    }
    const std::size_t i = planned_.todo[next_++];
    w.row = i;
    w.limit_s = isolation_.wall_limit_s.empty()
                    ? 0.0
                    : isolation_.wall_limit_s[static_cast<std::size_t>(planned_.plan[i].config)];
    if (w.ready) startClock(w);
    // A worker already gone is noticed by the loop (its socket ends), and its row is charged.
    (void)sendFrame(w.fd, taskPayload(planned_.plan[i]));
  }

  void startClock(Worker& w) {
    if (w.limit_s > 0)
      w.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(w.limit_s));
  }

  void finish(std::size_t i, EpisodeRow row) {
    if (options_.row_sink) options_.row_sink(row);
    planned_.slots[i] = std::move(row);
    ++finished_;
    ++done_;
    if (options_.progress) {
      try {
        options_.progress(done_, planned_.plan.size());
      } catch (...) {
        // Progress display must never change or abort a batch.
      }
    }
  }

  void takeFrames(Worker& w) {
    while (std::optional<std::string> payload = w.frames.next()) {
      if (*payload == kHelloPayload) {
        w.ready = true;
        if (w.row) startClock(w);
        continue;
      }
      if (payload->rfind("Q ", 0) == 0) {
        askReach(w, payload->substr(2));
        continue;
      }
      if (const std::optional<int> count = parseReachComputed(*payload)) {
        reachComputed(w, *count);
        continue;
      }
      std::optional<EpisodeRow> row = parseRowPayload(*payload);
      if (!row || !w.row) throw std::runtime_error("a worker sent a malformed row");
      const std::size_t i = *w.row;
      // The plan, not the worker, says which row this is.
      row->config = planned_.plan[i].config;
      row->episode = planned_.plan[i].episode;
      finish(i, std::move(*row));
      assign(w);
    }
  }

  std::size_t indexOf(const Worker& w) const {
    return static_cast<std::size_t>(&w - workers_.data());
  }

  void askReach(Worker& w, const std::string& key) {
    ReachState& state = reach_[key];
    if (state.count) {
      (void)sendFrame(w.fd, reachAnswerPayload(*state.count));
    } else if (state.computing) {
      state.waiting.push_back(indexOf(w));
    } else {
      state.computing = indexOf(w);
      w.computing = key;
      (void)sendFrame(w.fd, kReachComputePayload);
    }
  }

  void reachComputed(Worker& w, int count) {
    const auto it = reach_.find(w.computing);
    if (w.computing.empty() || it == reach_.end())
      throw std::runtime_error("a worker reported a reach analysis it was not asked for");
    w.computing.clear();
    ReachState& state = it->second;
    state.count = count;
    state.computing.reset();
    for (const std::size_t j : state.waiting)
      (void)sendFrame(workers_[j].fd, reachAnswerPayload(count));
    state.waiting.clear();
  }

  // A worker that is gone waits for nothing, and what it was computing passes to a waiter.
  void forgetReach(Worker& w) {
    const std::size_t j = indexOf(w);
    for (auto& [key, state] : reach_)
      state.waiting.erase(std::remove(state.waiting.begin(), state.waiting.end(), j),
                          state.waiting.end());
    if (w.computing.empty()) return;
    const std::string key = std::move(w.computing);
    w.computing.clear();
    ReachState& state = reach_[key];
    state.computing.reset();
    if (state.waiting.empty()) return;
    const std::size_t next = state.waiting.front();
    state.waiting.erase(state.waiting.begin());
    state.computing = next;
    workers_[next].computing = key;
    (void)sendFrame(workers_[next].fd, kReachComputePayload);
  }

  // The worker is gone (or killed): collect it, charge its row `message` (none: the row stays
  // missing), and start another if rows remain.
  void reap(Worker& w, const std::optional<std::string>& message) {
    forgetReach(w);
    close(w.fd);
    w.fd = -1;
    const std::optional<std::size_t> row = w.row;
    w.row.reset();
    w.pid = -1;
    if (row && message) finish(*row, errorRow(set_, planned_.plan[*row], *message));
    if (!stopped() && next_ < planned_.todo.size()) start(w);
  }

  std::string deathMessage(Worker& w) {
    const int status = launcher_.collect(w.pid);
    return workerDeathMessage(status, w.crumbs.outOfMemory(), isolation_.memory_limit_bytes,
                              w.crumbs.label());
  }

  void kill9(Worker& w) {
    launcher_.kill(w.pid);
    (void)launcher_.collect(w.pid);
  }

  // On the way out of a failed batch: no worker may outlive it, whatever else fails.
  void killAll() noexcept {
    for (Worker& w : workers_)
      if (w.pid > 0) {
        try {
          kill9(w);
        } catch (...) {
          // The fork server is gone, and its workers died with it.
        }
        close(w.fd);
        w.pid = -1;
      }
  }

  void loop() {
    std::optional<Clock::time_point> stop_deadline;
    for (;;) {
      std::vector<pollfd> fds;
      std::vector<Worker*> polled;
      Clock::time_point wake = Clock::now() + std::chrono::milliseconds(100);  // the stop flag
      for (Worker& w : workers_)
        if (w.pid > 0) {
          fds.push_back({w.fd, POLLIN, 0});
          polled.push_back(&w);
          wake = std::min(wake, w.deadline);
        }
      if (polled.empty()) return;
      if (stop_deadline) wake = std::min(wake, *stop_deadline);
      const auto wait = std::chrono::ceil<std::chrono::milliseconds>(wake - Clock::now());
      const int ready =
          poll(fds.data(), fds.size(), static_cast<int>(std::max<long>(0, wait.count())));
      if (ready < 0 && errno != EINTR) throw std::runtime_error("poll on the workers failed");
      for (std::size_t k = 0; k < polled.size(); ++k) {
        Worker& w = *polled[k];
        if (ready <= 0 || fds[k].revents == 0) continue;
        const bool open = w.frames.readFrom(w.fd);
        takeFrames(w);
        if (!open) {
          // The worker exited or died. Between rows (its work done, or the parent's stop) that is
          // the normal end; during one, the row is an error naming what it was running.
          if (w.row)
            reap(w, deathMessage(w));
          else {
            (void)launcher_.collect(w.pid);
            reap(w, std::nullopt);
          }
        }
      }
      const Clock::time_point now = Clock::now();
      for (Worker& w : workers_)
        if (w.pid > 0 && w.row && now >= w.deadline) {
          const double limit_s = w.limit_s;
          kill9(w);
          reap(w, wallLimitMessage(limit_s, w.crumbs.label()));
        }
      if (stopped()) {
        // No new rows start; the running ones get the grace period, then are abandoned (their
        // rows stay missing and --resume runs them).
        if (!stop_deadline)
          stop_deadline = now + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(isolation_.stop_grace_s));
        for (Worker& w : workers_)
          if (w.pid > 0 && !w.row && !w.closed) assign(w);  // closes it
        if (now >= *stop_deadline)
          for (Worker& w : workers_)
            if (w.pid > 0) {
              kill9(w);
              reap(w, std::nullopt);
            }
      }
    }
  }

  const ScenarioSet& set_;
  const BatchOptions& options_;
  const IsolationOptions& isolation_;
  WorkerLauncher launcher_;
  PlannedRows planned_;
  std::vector<Worker> workers_;  // reserved once: indices and addresses stay
  std::map<std::string, ReachState> reach_;
  std::size_t next_ = 0;      // into planned_.todo
  std::size_t finished_ = 0;  // rows of todo with a result
  std::size_t done_ = 0;      // rows of the plan with a result (for progress)
};

}  // namespace

std::string workerDeathMessage(int wait_status, bool out_of_memory,
                               std::uint64_t memory_limit_bytes, const std::string& label) {
  const std::string where = " in " + labelOrOwn(label);
  if (out_of_memory ||
      (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == kWorkerOutOfMemoryExit))
    return "worker exceeded its memory limit (--worker-memory " + mebibytes(memory_limit_bytes) +
           ")" + where;
  if (WIFSIGNALED(wait_status))
    return "worker killed by " + signalName(WTERMSIG(wait_status)) + where;
  if (WIFEXITED(wait_status))
    return "worker exited with status " + std::to_string(WEXITSTATUS(wait_status)) + where;
  return "worker ended" + where;
}

std::string wallLimitMessage(double limit_s, const std::string& label) {
  char text[64];
  std::snprintf(text, sizeof text, "%g", limit_s);
  return "wall-clock limit exceeded (" + std::string(text) + " s) in " + labelOrOwn(label);
}

BatchResult runIsolatedBatch(const ScenarioSet& set, const BatchOptions& options,
                             const IsolationOptions& isolation) {
  return Pool(set, options, isolation).run();
}

}  // namespace ab
