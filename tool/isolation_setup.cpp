// The set-up of an isolated batch; see isolation_setup.hpp.
#include "tool/isolation_setup.hpp"

#include <cstdio>
#include <iostream>

#include "batch/plugins/labelled_components.hpp"
#include "batch/results/trace_writer.hpp"
#include "batch/runner/batch_runner.hpp"
#include "batch/runner/isolation_defaults.hpp"
#include "sim/episode/episode.hpp"

namespace ab::cli {

bool userCodeLoaded(const PluginRegistry& registry, const std::vector<LoadedPlugin>& controllers) {
  return !registry.loaded().empty() || !controllers.empty();
}

IsolationOptions isolationOptions(const std::vector<std::string>& command_line, int jobs,
                                  const ScenarioSet& set, std::optional<std::uint64_t> memory_mib,
                                  std::optional<double> episode_wall_limit_s) {
  IsolationOptions isolation;
  bool inserted = false;
  for (const std::string& arg : command_line) {
    isolation.worker_argv.push_back(arg);
    if (!inserted && arg == "run" && isolation.worker_argv.size() > 1) {
      isolation.worker_argv.push_back("--isolated-worker");
      isolation.worker_argv.push_back("{setup}");  // the pool fills in the worker's set-up
      inserted = true;
    }
  }
  const int workers = jobs == 0 ? defaultJobs() : jobs;
  isolation.memory_limit_bytes = memory_mib ? *memory_mib << 20 : defaultWorkerMemoryBytes(workers);
  for (const Scenario& config : set.configs)
    isolation.wall_limit_s.push_back(episode_wall_limit_s ? *episode_wall_limit_s
                                                          : defaultEpisodeWallLimit_s(config));
  return isolation;
}

std::string stopGraceNote(const IsolationOptions& isolation) {
  char grace[32];
  std::snprintf(grace, sizeof grace, "%g", isolation.stop_grace_s);
  return "the running ones have " + std::string(grace) +
         " s to finish and be saved, then are stopped, and --resume reruns them";
}

int serveRows(WorkerProcess& worker, PluginRegistry& registry, const ScenarioSet& set,
              const std::string& trace_dir) {
  labelUserComponents(registry.mutableComponents(), worker.crumbs());
  TraceSink traces;
  if (!trace_dir.empty())
    traces = [&trace_dir](const EpisodeRow& row, const EpisodeTrace& t) {
      writeEpisodeTrace(trace_dir, row.config, row.episode, t);
    };
  return worker.serve(set, runEpisode, traces, true);
}

std::unique_ptr<ForkServer> startForkServer(PluginRegistry& registry, const ScenarioSet& set,
                                            const std::string& trace_dir) {
  // The references stay valid in every copy: the server never returns from its fork, and
  // neither does a worker from its own.
  std::unique_ptr<ForkServer> server =
      ForkServer::start([&registry, &set, &trace_dir](const WorkerSetup& setup) {
        WorkerProcess worker(setup);
        return serveRows(worker, registry, set, trace_dir);
      });
  if (!server)
    std::cerr << "aislebench: other threads already run in this process (a library or plugin "
                 "started them), so each isolated worker starts the tool afresh instead of being "
                 "forked from the loaded scenario (about 0.3 CPU s more per worker)\n";
  return server;
}

}  // namespace ab::cli
