// `aislebench run`: loads the scenario, runs its episodes on the worker pool and writes the
// result CSV, its manifest, the timing file and (with --trace) per-episode trajectories. Rows go
// to the journal OUT.csv.journal as they finish, so --resume continues a killed or stopped run.
// With user code loaded the episodes run in isolated worker processes (batch/runner/worker_pool),
// forked from the loaded state (tool/isolation_setup) or, when that cannot be, the same
// command started again with the hidden --isolated-worker option.
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <system_error>

#include "batch/results/build_info.hpp"
#include "batch/results/csv_reader.hpp"
#include "batch/results/file_io.hpp"
#include "batch/results/manifest.hpp"
#include "batch/results/result_csv.hpp"
#include "batch/results/row_journal.hpp"
#include "batch/results/trace_writer.hpp"
#include "batch/runner/batch_runner.hpp"
#include "batch/runner/determinism_check.hpp"
#include "batch/runner/progress.hpp"
#include "batch/runner/stop_signals.hpp"
#include "batch/runner/worker_pool.hpp"
#include "batch/runner/worker_process.hpp"
#include "robot/api/input_error.hpp"
#include "sim/episode/episode.hpp"
#include "sim/scenario/load.hpp"
#include "tool/cli_checks.hpp"
#include "tool/command_scenario.hpp"
#include "tool/commands.hpp"
#include "tool/isolation_setup.hpp"
#include "tool/ompl_log_collector.hpp"
#include "tool/python_plugins.hpp"
#include "tool/row_sink_hook.hpp"
#include "tool/run_args.hpp"
#include "tool/run_summary.hpp"
#include "tool/webots_run.hpp"

namespace ab::cli {
namespace {


std::uint64_t parseSeed(const std::string& text) {
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    throw InputError("--seed", 0, "",
                     "expected a whole number 0..18446744073709551615, got '" + text + "'");
  return value;
}

// Exit code of a finished CSV: 3 when any row has status=error.
int exitCodeOf(const CsvTable& table) {
  const std::size_t status = table.requireColumn("status");
  for (const auto& row : table.rows)
    if (row[status] == statusName(EpisodeStatus::Error)) return kExitEpisodeErrors;
  return kExitOk;
}

// The command to type to continue: the same arguments plus --resume.
std::string resumeCommand(const std::vector<std::string>& command_line) {
  std::string text;
  bool has_resume = false;
  for (const std::string& arg : command_line) {
    text += (text.empty() ? "" : " ") + arg;
    has_resume = has_resume || arg == "--resume";
  }
  return has_resume ? text : text + " --resume";
}

// --resume with no journal: the run finished before (the journal is removed last). Its manifest
// must carry this batch's key; then there is nothing to run.
int resumeFinished(const RunArgs& args, const std::string& key) {
  const std::string manifest = manifestPath(args.output);
  if (!std::filesystem::is_regular_file(args.output) || !std::filesystem::is_regular_file(manifest))
    return -1;
  if (manifestBatchKey(readTextFile(manifest)) != key)
    throw InputError(manifest, 0, "batch_key",
                     "this output belongs to another batch (scenario, options, --shard/--episode "
                     "or tool build differ); run without --resume to overwrite it");
  std::cerr << "aislebench: " << args.output << " is already complete; nothing to resume\n";
  return exitCodeOf(readCsvFile(args.output));
}

int runCommand(const RunArgs& args, const Context& context) {
  // A worker ties itself to the parent and sets its limits before any user code is loaded.
  std::optional<WorkerProcess> worker;
  if (!args.isolated_worker.empty()) worker.emplace(parseWorkerSetup(args.isolated_worker));
  LoadOptions load;
  // A Webots world brings its controller; --controller names one for any scenario. Either is
  // the scenario's program, ahead of the --set lines (which may still change its parameters).
  const bool world = isWebotsWorld(args.scenario);
  WorldRun world_run;
  if (world) world_run = prepareWorldRun(args.scenario);
  const std::string controller = !args.controller.empty() ? args.controller : world_run.controller;
  if (!controller.empty())
    for (Override& o : controllerOverrides(controller, args.controller_args))
      load.overrides.push_back(std::move(o));
  for (Override& o : world_run.robot) load.overrides.push_back(std::move(o));
  if (*args.step_wall_limit_opt)
    load.overrides.push_back(
        {"program.params.step_wall_limit_s", std::to_string(args.step_wall_limit_s)});
  if (*args.seed_opt) load.seed = parseSeed(args.seed);
  if (*args.episodes_opt) load.episodes = args.episodes;
  // The registry: the built-ins and what each plugin adds, from --plugin and the scenario's
  // plugins: list (it outlives the scenarios and the batch).
  CommandScenario loaded = loadCommandScenario({args.scenario, args.sets, args.plugins},
                                               std::move(load), world ? &world_run.yaml : nullptr);
  PluginRegistry& registry = *loaded.registry;
  ScenarioSet& set = loaded.set;
  if (!args.keep_logs.empty()) {
    std::filesystem::create_directories(args.keep_logs);
    for (Scenario& config : set.configs)
      config.program.log_dir = std::filesystem::absolute(args.keep_logs).string();
  }
  if (worker) return serveRows(*worker, registry, set, args.trace_dir);
  // Every controller file is read now: a missing one is bad input before any episode runs.
  const std::vector<LoadedPlugin> controllers = recordedControllers(set);
  if (args.isolate && !args.ompl_log.empty())
    throw InputError("--ompl-log", 0, "",
                     "cannot be combined with --isolate (the plans stay in "
                     "the workers); use --no-isolate");
  const bool isolated = args.isolate || (!args.no_isolate && args.ompl_log.empty() &&
                                         userCodeLoaded(registry, controllers));

  BatchOptions options;
  options.jobs = *args.jobs_opt ? args.jobs : 0;
  if (!*args.jobs_opt && !isolated && loadsPythonPlugins(registry)) {
    // One interpreter: its calls take turns under the GIL, and two threads taking turns cost
    // more than they gain, so the default is one worker.
    options.jobs = 1;
    std::cerr << "aislebench: Python components run in one interpreter here, so -j defaults to "
                 "1; aislebench.run(..., jobs=N) from Python runs them in N processes\n";
  }
  if (const int cores = defaultJobs(); options.jobs > cores)
    std::cerr << "aislebench: -j " << options.jobs << " is more than the " << cores
              << " cores here: " << options.jobs << " worker threads share them\n";
  if (*args.shard_opt) options.selection.shard = parseShard(args.shard);
  if (*args.episode_opt) options.selection.episode = args.episode;
  const std::size_t total = selectRows(set, options.selection).size();

  if (!args.trace_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.trace_dir, ec);
    if (ec || !std::filesystem::is_directory(args.trace_dir))
      throw InputError(
          args.trace_dir, 0, "--trace",
          "cannot create the trace directory" + (ec ? ": " + ec.message() : std::string()));
  }
  // The OMPL log holds the plans of the episodes this invocation runs: a resumed run would
  // leave out those done before the interruption.
  if (!args.ompl_log.empty() && args.resume)
    throw InputError("--ompl-log", 0, "", "cannot be combined with --resume");
  OmplLogCollector ompl_log;
  if (!args.trace_dir.empty() || !args.ompl_log.empty())
    options.trace_sink = [&args, &ompl_log](const EpisodeRow& row, const EpisodeTrace& t) {
      if (!args.trace_dir.empty()) writeEpisodeTrace(args.trace_dir, row.config, row.episode, t);
      if (!args.ompl_log.empty()) ompl_log.add(row, t);
    };
  const BuildInfo build = buildInfo();
  const std::string key = batchKey(
      set, options.selection, build.tool_version + " " + build.git_commit + " " + build.compiler);
  const std::string journal_path = journalPath(args.output);
  std::optional<RowJournal> journal;
  if (args.resume && std::filesystem::exists(journal_path)) {
    JournalContents done = readJournal(journal_path, key);
    if (done.dropped_bytes > 0)
      std::cerr << "aislebench: dropping a torn last record (" << done.dropped_bytes
                << " bytes) from " << journal_path << "\n";
    std::cerr << "aislebench: resuming: " << done.rows.size() << " of " << total
              << " rows already done\n";
    options.done_rows = std::move(done.rows);
    journal.emplace(RowJournal::reopen(journal_path, done.valid_bytes));
  } else {
    if (args.resume)
      if (const int code = resumeFinished(args, key); code >= 0) return code;
    if (!args.resume && std::filesystem::exists(journal_path))
      std::cerr << "aislebench: starting over; the interrupted run's " << journal_path
                << " is replaced (--resume would have continued it)\n";
    journal.emplace(RowJournal::create(journal_path, key));
  }
  options.row_sink = [&journal](const EpisodeRow& row) { journal->append(row); };
  options.require_finite = true;

  ProgressMeter meter(total, ProgressMeter::stderrIsTerminal());
  options.progress = [&meter](std::size_t done, std::size_t) { meter.update(done); };

  IsolationOptions isolation;
  std::unique_ptr<ForkServer> fork_server;
  if (isolated) {
    isolation = isolationOptions(
        context.command_line, options.jobs, set,
        *args.worker_memory_opt ? std::optional<std::uint64_t>(args.worker_memory_mib)
                                : std::nullopt,
        *args.wall_limit_opt ? std::optional<double>(args.episode_wall_limit_s) : std::nullopt);
    // Forked here, while this process still runs one thread (the stop watcher below is the
    // first it starts), and after everything the workers need is loaded.
    fork_server = startForkServer(registry, set, args.trace_dir);
    isolation.fork_server = fork_server.get();
  }
  const auto runRows = [&](const BatchOptions& batch) {
    return isolated ? runIsolatedBatch(set, batch, isolation) : runBatch(set, runEpisode, batch);
  };

  // Wall clock for the timing file and progress only; it never reaches the CSV or manifest.
  const auto start = std::chrono::steady_clock::now();
  BatchResult result;
  int stop_signal = 0;
  {
    const StopOnSignals stop("Resume with: " + resumeCommand(context.command_line) + "\n",
                             isolated ? stopGraceNote(isolation) : kRunningFinishNote);
    options.stop = &stop.flag();
    if (test_row_sink_wrapper)
      options.row_sink = test_row_sink_wrapper(std::move(options.row_sink), stop.flag());
    result = runRows(options);
    stop_signal = stop.signal();
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  meter.finish();
  journal->sync();
  if (result.interrupted()) {
    // The CSV is written only whole: a partial one could pass for a finished run.
    std::cerr << "aislebench: interrupted: " << result.rows.size() << " of " << total
              << " rows done and saved in " << journal_path << "; " << args.output
              << " not written.\nResume with: " << resumeCommand(context.command_line) << "\n";
    return 128 + (stop_signal > 0 ? stop_signal : SIGINT);
  }

  writeFileAtomically(args.output, resultCsv(set, result.rows));
  if (!args.ompl_log.empty()) ompl_log.write(args.ompl_log, set);
  RunManifest manifest;
  manifest.build = build;
  manifest.command_line = context.command_line;
  manifest.selection = options.selection;
  manifest.rows = result.rows.size();
  manifest.batch_key = key;
  manifest.plugins = registry.loaded();
  manifest.controllers = controllers;
  writeFileAtomically(manifestPath(args.output), manifestText(manifest, set));
  // Speeds of what this invocation ran: rows resumed from the journal took no time here.
  const std::size_t resumed_rows = options.done_rows.size();
  const RunSpeed speed{wall_s, result.rows.size() - resumed_rows,
                       totalSimTime(result.rows) - totalSimTime(options.done_rows)};
  writeFileAtomically(
      timingPath(args.output),
      timingText(withCpuTimes({wall_s, speed.computed_rows, speed.computed_sim_s, 0.0, 0.0})));
  // Last: until the CSV and manifest are in place, the journal can still finish the run.
  journal.reset();
  std::filesystem::remove(journal_path);

  printRunSummary(std::cerr, args.scenario.empty() ? set.source : args.scenario, set, result.rows,
                  speed, {args.output, manifestPath(args.output)});
  if (args.check_determinism) {
    BatchOptions again;
    again.jobs = options.jobs;
    again.selection = options.selection;
    again.require_finite = true;
    again.reverse = true;
    const BatchResult second = runRows(again);
    if (const std::optional<RowDifference> d = firstDifference(set, result.rows, second.rows)) {
      std::cerr << "aislebench: --check-determinism: config " << d->config << " episode "
                << d->episode << " differs in column " << d->column << " ('" << d->first
                << "' in the first pass, '" << d->second
                << "' in the second): a component depends on something other than its inputs "
                   "and seeds (a clock, device entropy, shared state)\n";
      return kExitRegression;
    }
    std::cerr << "aislebench: --check-determinism: a second pass in reverse order gave the same "
              << second.rows.size() << " rows byte for byte\n";
  }
  std::size_t errors = 0;
  for (const EpisodeRow& row : result.rows) errors += row.status == EpisodeStatus::Error;
  if (errors > 0) {
    std::cerr << "aislebench: " << errors << " of " << result.rows.size()
              << " episodes ended with status=error (see the message column of " << args.output
              << ")\n";
    return kExitEpisodeErrors;
  }
  if (ProgressMeter::stderrIsTerminal())
    std::cerr << "aislebench: wrote " << result.rows.size() << " rows to " << args.output << "\n";
  return kExitOk;
}

}  // namespace

Command addRunCommand(CLI::App& app, const Context& context) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "Run a scenario's seeded episodes and write a CSV");
  addRunOptions(*sub, *args);
  return {sub, [args, &context] { return runCommand(*args, context); }};
}

}  // namespace ab::cli
