// The batch runner on a TBB arena: each row's result goes to its own slot, so the output order
// is the plan's order, never the completion order; see batch_runner.hpp.
#include "batch/runner/batch_runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "robot/api/input_error.hpp"
#include "robot/rng/rng.hpp"
#include "sim/score/metrics.hpp"

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
#endif

namespace ab {
namespace {

// TBB orders what the caller did before parallel_for before every task, and every task before
// parallel_for returns, but it does so inside libtbb.so, which ThreadSanitizer does not
// instrument: without these annotations TSan reports the rows' slots, the plan and memory
// recycled between batches as races. In a TSan build they state the same order to it (on the
// address of the batch's counter, and of each copy of the body: AnnotatedBody); in any other
// build they are nothing.
void tsanRelease([[maybe_unused]] const void* sync) {
#if defined(__SANITIZE_THREAD__)
  __tsan_release(const_cast<void*>(sync));
#endif
}

void tsanAcquire([[maybe_unused]] const void* sync) {
#if defined(__SANITIZE_THREAD__)
  __tsan_acquire(const_cast<void*>(sync));
#endif
}

// parallel_for's body. TBB copies it into every task it splits off (after the task's range, in
// the same constructor) and hands the task to another worker inside libtbb; each copy
// announces itself, and the worker running it takes that announcement before reading its
// range or the per-row function, so TSan sees the hand-off TBB makes unseen.
template <class RunRow>
class AnnotatedBody {
 public:
  explicit AnnotatedBody(const RunRow& run) : run_(&run) { tsanRelease(this); }
  AnnotatedBody(const AnnotatedBody& other) : run_(other.run_) { tsanRelease(this); }
  AnnotatedBody& operator=(const AnnotatedBody&) = delete;
  void operator()(const tbb::blocked_range<std::size_t>& range) const {
    tsanAcquire(this);
    for (std::size_t k = range.begin(); k != range.end(); ++k) (*run_)(k);
  }

 private:
  const RunRow* run_;
};

// The first infinite metric, named, or "" when every metric is finite or NaN.
std::string infiniteMetric(const EpisodeRow& row) {
  const auto registry = metricRegistry();
  for (std::size_t i = 0; i < row.metrics.size() && i < registry.size(); ++i)
    if (std::isinf(row.metrics[i]))
      return std::string(registry[i].name) + "=" + (row.metrics[i] > 0 ? "inf" : "-inf");
  return "";
}

}  // namespace

bool BatchResult::anyError() const {
  for (const EpisodeRow& row : rows)
    if (row.status == EpisodeStatus::Error) return true;
  return false;
}

EpisodeRow errorRow(const ScenarioSet& set, RowRef ref, std::string message) {
  EpisodeRow row;
  row.config = ref.config;
  row.episode = ref.episode;
  row.seed = deriveEpisodeSeed(set.configs[static_cast<std::size_t>(ref.config)].seed,
                               static_cast<std::uint64_t>(ref.config),
                               static_cast<std::uint64_t>(ref.episode));
  row.status = EpisodeStatus::Error;
  row.message = std::move(message);
  row.metrics.assign(metricRegistry().size(), std::numeric_limits<double>::quiet_NaN());
  return row;
}

int defaultJobs() { return std::max(1, tbb::info::default_concurrency()); }

EpisodeRow runRow(const ScenarioSet& set, RowRef ref, const EpisodeFn& episode,
                  const TraceSink& trace_sink, bool require_finite, WorkerResources* resources) {
  const Scenario& scenario = set.configs[static_cast<std::size_t>(ref.config)];
  // The episode's GL context leaves this thread with it, however the episode ends (the batch
  // destroys the resources on another thread; --check-determinism's second pass once crashed
  // on a thread still pointing at a context the first pass had destroyed).
  struct Release {
    WorkerResources* resources;
    ~Release() {
      if (resources) resources->releaseThread();
    }
  } release{resources};
  EpisodeRow row;
  try {
    EpisodeOutput out =
        episode(scenario, ref.config, ref.episode, static_cast<bool>(trace_sink), resources);
    row = std::move(out.row);
    // The plan, not the episode function, says which row this is.
    row.config = ref.config;
    row.episode = ref.episode;
    const std::size_t n = metricRegistry().size();
    if (row.metrics.size() > n)
      return errorRow(set, ref,
                      "episode returned " + std::to_string(row.metrics.size()) +
                          " metrics, the registry has " + std::to_string(n));
    // A row that stopped early may carry fewer metrics: the rest were not measured.
    row.metrics.resize(n, std::numeric_limits<double>::quiet_NaN());
    if (const std::string bad = require_finite ? infiniteMetric(row) : ""; !bad.empty()) {
      // Keep the measured values: they show where the state went bad.
      row.status = EpisodeStatus::Error;
      row.message = "non-finite result " + bad + (row.message.empty() ? "" : "; " + row.message);
    }
    if (trace_sink) trace_sink(row, out.trace);
  } catch (const std::exception& e) {
    return errorRow(set, ref, std::string("exception: ") + e.what());
  } catch (...) {
    return errorRow(set, ref, "exception of unknown type");
  }
  return row;
}

PlannedRows planRows(const ScenarioSet& set, const BatchOptions& options) {
  if (options.jobs < 0)
    throw InputError("-j", 0, "", "jobs must be at least 1, got " + std::to_string(options.jobs));
  PlannedRows rows;
  std::vector<RowRef>& plan = rows.plan;
  plan = selectRows(set, options.selection);
  std::map<std::pair<int, int>, std::size_t> slot_of;
  for (std::size_t i = 0; i < plan.size(); ++i) slot_of[{plan[i].config, plan[i].episode}] = i;

  // Slots in plan order; a slot stays empty when `stop` skipped its row.
  std::vector<std::optional<EpisodeRow>>& slots = rows.slots;
  slots.resize(plan.size());
  for (const EpisodeRow& row : options.done_rows) {
    const auto it = slot_of.find({row.config, row.episode});
    const std::string name =
        "config " + std::to_string(row.config) + " episode " + std::to_string(row.episode);
    if (it == slot_of.end())
      throw InputError("--resume", 0, "", "finished row " + name + " is not part of this run");
    if (slots[it->second]) throw InputError("--resume", 0, "", "row " + name + " given twice");
    slots[it->second] = row;
  }
  for (std::size_t i = 0; i < plan.size(); ++i)
    if (!slots[i]) rows.todo.push_back(i);
  if (options.reverse) std::reverse(rows.todo.begin(), rows.todo.end());
  return rows;
}

BatchResult runBatch(const ScenarioSet& set, const EpisodeFn& episode,
                     const BatchOptions& options) {
  PlannedRows planned = planRows(set, options);
  const std::vector<RowRef>& plan = planned.plan;
  std::vector<std::optional<EpisodeRow>>& slots = planned.slots;
  const std::vector<std::size_t>& todo = planned.todo;

  const int jobs = options.jobs == 0 ? defaultJobs() : options.jobs;
  std::atomic<std::size_t> done{plan.size() - todo.size()};
  std::atomic<std::size_t> skipped{0};
  if (!todo.empty()) {
    // One set of worker resources (the camera's GL context) per thread of the arena; the reach
    // analyses once per batch.
    const auto reach = std::make_shared<ReachCache>();
    tbb::enumerable_thread_specific<WorkerResources> resources(
        [reach] { return WorkerResources(reach); });
    // TBB caps its workers at the core count and says so on stderr in words of its own; a -j
    // above the cores asks for that many threads, so the cap is lifted while this batch runs.
    std::optional<tbb::global_control> allow;
    if (jobs > defaultJobs()) allow.emplace(tbb::global_control::max_allowed_parallelism, jobs);
    tbb::task_arena arena(jobs);
    // Row k of `todo`. Everything it touches is released on `done` at its end, for the caller
    // to acquire once parallel_for returns.
    const auto run_row = [&](std::size_t k) {
      tsanAcquire(&done);
      if (options.stop && options.stop->load()) {
        skipped.fetch_add(1);
      } else {
        const std::size_t i = todo[k];
        EpisodeRow row = runRow(set, plan[i], episode, options.trace_sink, options.require_finite,
                                &resources.local());
        if (options.row_sink) options.row_sink(row);
        slots[i] = std::move(row);
        const std::size_t now = done.fetch_add(1) + 1;
        if (options.progress) {
          try {
            options.progress(now, plan.size());
          } catch (...) {
            // Progress display must never change or abort a batch.
          }
        }
      }
      tsanRelease(&done);
    };
    tsanRelease(&done);
    arena.execute([&] {
      // Grain 1 with the simple partitioner: episodes are long and uneven, so every row is its
      // own task and idle workers steal single rows.
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, todo.size(), 1),
                        AnnotatedBody<decltype(run_row)>(run_row), tbb::simple_partitioner());
    });
    tsanAcquire(&done);
  }
  BatchResult result;
  result.not_run = skipped.load();
  for (std::optional<EpisodeRow>& slot : slots)
    if (slot) result.rows.push_back(std::move(*slot));
  return result;
}

}  // namespace ab
