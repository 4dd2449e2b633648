// The batch runner on a TBB arena: each row's result goes to its own slot, so the output order
// is the plan's order, never the completion order; see batch_runner.hpp.
#include "core/batch/batch_runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <string>

#include "core/rng/rng.hpp"
#include "core/scenario/input_error.hpp"
#include "core/score/metrics.hpp"

namespace ab {
namespace {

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

}  // namespace

bool BatchResult::anyError() const {
  for (const EpisodeRow& row : rows)
    if (row.status == EpisodeStatus::Error) return true;
  return false;
}

int defaultJobs() { return std::max(1, tbb::info::default_concurrency()); }

EpisodeRow runRow(const ScenarioSet& set, RowRef ref, const EpisodeFn& episode,
                  const TraceSink& trace_sink) {
  const Scenario& scenario = set.configs[static_cast<std::size_t>(ref.config)];
  EpisodeRow row;
  try {
    EpisodeOutput out = episode(scenario, ref.config, ref.episode, static_cast<bool>(trace_sink));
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
    if (trace_sink) trace_sink(row, out.trace);
  } catch (const std::exception& e) {
    return errorRow(set, ref, std::string("exception: ") + e.what());
  } catch (...) {
    return errorRow(set, ref, "exception of unknown type");
  }
  return row;
}

BatchResult runBatch(const ScenarioSet& set, const EpisodeFn& episode,
                     const BatchOptions& options) {
  if (options.jobs < 0)
    throw InputError("-j", 0, "", "jobs must be at least 1, got " + std::to_string(options.jobs));
  const std::vector<RowRef> plan = selectRows(set, options.selection);
  BatchResult result;
  result.rows.resize(plan.size());
  if (plan.empty()) return result;

  const int jobs = options.jobs == 0 ? defaultJobs() : options.jobs;
  std::atomic<std::size_t> done{0};
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    // Grain 1 with the simple partitioner: episodes are long and uneven, so every row is its
    // own task and idle workers steal single rows.
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, plan.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i != range.end(); ++i) {
            result.rows[i] = runRow(set, plan[i], episode, options.trace_sink);
            const std::size_t now = done.fetch_add(1) + 1;
            if (options.progress) {
              try {
                options.progress(now, plan.size());
              } catch (...) {
                // Progress display must never change or abort a batch.
              }
            }
          }
        },
        tbb::simple_partitioner());
  });
  return result;
}

}  // namespace ab
