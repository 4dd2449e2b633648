// The batch runner: runs the selected (config, episode) rows on a TBB worker arena and returns
// them in (config, episode) order, whatever the thread count or completion order.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/batch/episode.hpp"
#include "core/batch/episode_row.hpp"
#include "core/batch/row_plan.hpp"
#include "core/scenario/scenario.hpp"

namespace ab {

// What the runner calls per row; the CLI passes ab::runEpisode. Called concurrently from
// several threads with the same (immutable) Scenario.
using EpisodeFn = std::function<EpisodeOutput(const Scenario& scenario, int config_index,
                                              int episode_index, bool keep_trace)>;

// Receives each finished episode's trace on the worker thread that ran it (so traces never
// pile up in memory). Must be safe to call concurrently for different rows.
using TraceSink = std::function<void(const EpisodeRow& row, const EpisodeTrace& trace)>;

// Told after each finished row how many of `total` rows are done; called from worker threads,
// so it must be thread-safe. For progress display only: it never influences results.
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

struct BatchOptions {
  int jobs = 0;            // worker threads; 0 = defaultJobs()
  RowSelection selection;  // all rows, a shard, or one episode
  TraceSink trace_sink;    // set = keep traces (keep_trace = true) and hand them here
  ProgressFn progress;
};

struct BatchResult {
  std::vector<EpisodeRow> rows;  // in (config, episode) order
  bool anyError() const;
};

// The number of cores TBB may use in this process (respects the CPU affinity mask).
int defaultJobs();

// Runs one row: calls `episode`, and turns an escaping exception (or a row whose metrics do
// not match the registry) into a status=error row. config and episode come from `ref`.
EpisodeRow runRow(const ScenarioSet& set, RowRef ref, const EpisodeFn& episode,
                  const TraceSink& trace_sink);

// Runs the selected rows. Throws InputError for a bad selection or jobs < 0.
BatchResult runBatch(const ScenarioSet& set, const EpisodeFn& episode, const BatchOptions& options);

}  // namespace ab
