// The batch runner: runs the selected (config, episode) rows on a TBB worker arena and returns
// them in (config, episode) order, whatever the thread count or completion order.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "batch/results/row_plan.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/episode_row.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// What the runner calls per row; the CLI passes ab::runEpisode. Called concurrently from
// several threads with the same (immutable) Scenario.
// `resources` belong to the calling worker thread (one per worker, reused across its rows).
using EpisodeFn =
    std::function<EpisodeOutput(const Scenario& scenario, int config_index, int episode_index,
                                bool keep_trace, WorkerResources* resources)>;

// Receives each finished episode's trace on the worker thread that ran it (so traces never
// pile up in memory). Must be safe to call concurrently for different rows.
using TraceSink = std::function<void(const EpisodeRow& row, const EpisodeTrace& trace)>;

// Told after each finished row how many of `total` rows are done; called from worker threads,
// so it must be thread-safe. For progress display only: it never influences results.
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

// Receives each finished row on the worker thread that ran it, before the next row starts there
// (the resume journal appends it). Must be thread-safe; an exception from it ends the batch.
using RowSink = std::function<void(const EpisodeRow& row)>;

struct BatchOptions {
  int jobs = 0;            // worker threads; 0 = defaultJobs()
  RowSelection selection;  // all rows, a shard, or one episode
  TraceSink trace_sink;    // set = keep traces (keep_trace = true) and hand them here
  ProgressFn progress;
  RowSink row_sink;
  // Rows finished by an earlier, interrupted run (--resume): they take their places in the
  // result and are not run again. Each must be a row of the selection, at most once.
  std::vector<EpisodeRow> done_rows;
  // When it becomes true (a SIGINT handler sets it), no further row starts; rows already running
  // finish and are kept. Null = never stop.
  const std::atomic<bool>* stop = nullptr;
  // An infinite metric makes the row status=error (see runRow). The CLI sets it: real episodes
  // report "not measured" as NaN, so inf there means a state went non-finite.
  bool require_finite = false;
  // Start the rows in the reverse of plan order (--check-determinism's second pass: other rows
  // meet in the workers, in another order). The result is in plan order all the same.
  bool reverse = false;
};

struct BatchResult {
  std::vector<EpisodeRow>
      rows;                 // the finished rows (done_rows included), in (config, episode) order
  std::size_t not_run = 0;  // rows skipped because `stop` was set
  bool anyError() const;
  bool interrupted() const { return not_run > 0; }
};

// The number of cores TBB may use in this process (respects the CPU affinity mask).
int defaultJobs();

// Runs one row: calls `episode`, and turns an escaping exception, a row whose metrics do not
// match the registry or, with require_finite, an infinite metric (a non-finite state the
// episode did not catch; NaN means "not measured" and stays allowed) into a status=error row.
// config and episode come from `ref`.
EpisodeRow runRow(const ScenarioSet& set, RowRef ref, const EpisodeFn& episode,
                  const TraceSink& trace_sink, bool require_finite = false,
                  WorkerResources* resources = nullptr);

// A status=error row for `ref` (its seed derived as the episode's would be, every metric NaN).
EpisodeRow errorRow(const ScenarioSet& set, RowRef ref, std::string message);

// The rows of a batch before it runs: the plan, one slot per planned row (done_rows already in
// theirs) and the plan indices still to run, in start order (reversed with options.reverse).
// Throws InputError as runBatch does.
struct PlannedRows {
  std::vector<RowRef> plan;
  std::vector<std::optional<EpisodeRow>> slots;
  std::vector<std::size_t> todo;
};
PlannedRows planRows(const ScenarioSet& set, const BatchOptions& options);

// Runs the selected rows that done_rows lacks. Throws InputError for a bad selection, jobs < 0
// or a done row outside the selection (or given twice).
BatchResult runBatch(const ScenarioSet& set, const EpisodeFn& episode, const BatchOptions& options);

}  // namespace ab
