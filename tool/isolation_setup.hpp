// How `aislebench run` sets up an isolated batch: whether it isolates by default (user code is
// loaded), the fork server its workers come from, the command line they are started with when
// there is none, their limits (the options given, else the documented defaults of
// batch/runner/isolation_defaults.hpp), and a worker's life.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "batch/plugins/plugin_registry.hpp"
#include "batch/plugins/plugins.hpp"
#include "batch/runner/fork_server.hpp"
#include "batch/runner/worker_pool.hpp"
#include "batch/runner/worker_process.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab::cli {

// Whenever user code is loaded (a plugin library, a .py file or a Webots controller), which can
// crash, hang or exhaust memory.
bool userCodeLoaded(const PluginRegistry& registry, const std::vector<LoadedPlugin>& controllers);

// The pool's options for `jobs` workers (0: the default count) started from `command_line`
// (this command's, with the hidden worker option inserted right after "run", so no option that
// takes the rest of the line can swallow it). Limits not given are the defaults.
IsolationOptions isolationOptions(const std::vector<std::string>& command_line, int jobs,
                                  const ScenarioSet& set, std::optional<std::uint64_t> memory_mib,
                                  std::optional<double> episode_wall_limit_s);

// What a first Ctrl-C or SIGTERM does to the isolated episodes in flight: they get the stop
// grace to finish and be saved, then their workers are killed and --resume reruns them.
std::string stopGraceNote(const IsolationOptions& isolation);

// A worker's life once the scenario and plugins are loaded, in a started worker or a forked
// one: labels the user components for its breadcrumbs, then runs the rows the parent sends
// (their traces go to `trace_dir` unless it is empty). Returns the worker's exit status.
int serveRows(WorkerProcess& worker, PluginRegistry& registry, const ScenarioSet& set,
              const std::string& trace_dir);

// The fork server of an isolated batch, forked now: `registry` and `set`, as they are, are the
// state every worker is forked with. Null when this process already runs more than one thread
// (its workers are then started afresh from the command line, and a note on stderr says so).
std::unique_ptr<ForkServer> startForkServer(PluginRegistry& registry, const ScenarioSet& set,
                                            const std::string& trace_dir);

}  // namespace ab::cli
