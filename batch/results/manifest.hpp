// The run manifest OUT.csv.json (what produced the CSV: tool, build, libraries, scenario,
// seeds, configs, command line, shard) and the separate wall-clock timing file
// OUT.csv.timing.json. The manifest holds nothing that changes from run to run of one command.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "batch/plugins/plugins.hpp"
#include "batch/results/row_plan.hpp"
#include "sim/episode/episode_row.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// Facts about the tool build, gathered by the command line tool (compile definitions).
struct BuildInfo {
  std::string tool_version;
  std::string git_commit;
  std::string compiler;
  std::vector<std::pair<std::string, std::string>> libraries;  // name, version
};

struct RunManifest {
  BuildInfo build;
  std::vector<std::string> command_line;  // argv as given
  RowSelection selection;                 // shard and --episode
  std::size_t rows = 0;                   // rows written
  std::string batch_key;                  // row_journal.hpp's batchKey; empty = not recorded
  std::vector<LoadedPlugin> plugins;      // --plugin libraries, in load order
  // The Webots controllers the configurations run (path, sha256; version: how it is started).
  std::vector<LoadedPlugin> controllers;
};

// The Webots controllers `set`'s configurations run, each file once, with its sha256.
std::vector<LoadedPlugin> recordedControllers(const ScenarioSet& set);

// The manifest file name for a result CSV: OUT.csv -> OUT.csv.json.
std::string manifestPath(const std::string& csv_path);
// The timing file name: OUT.csv -> OUT.csv.timing.json.
std::string timingPath(const std::string& csv_path);

// The manifest as pretty-printed JSON text (keys in a fixed order), ending in "\n". A non-empty
// batch_key is written last, as "batch_key".
std::string manifestText(const RunManifest& run, const ScenarioSet& set);

// The "batch_key" of manifest text, or "" when it has none or is not valid JSON.
std::string manifestBatchKey(const std::string& manifest_text);

struct RunTiming {
  double wall_s = 0.0;  // whole batch, wall clock
  std::size_t episodes = 0;
  double sim_s = 0.0;           // sum of the rows' sim_time_s
  double cpu_s = 0.0;           // the tool's own CPU time (user + system)
  double children_cpu_s = 0.0;  // its ended child processes' CPU time
};

// The calling process's CPU time and its ended children's, in seconds (getrusage).
RunTiming withCpuTimes(RunTiming timing);

// Sums sim_time_s over rows (non-finite values skipped).
double totalSimTime(const std::vector<EpisodeRow>& rows);

// Wall seconds, episodes per second, simulated seconds per wall second, as JSON text.
std::string timingText(const RunTiming& timing);

}  // namespace ab
