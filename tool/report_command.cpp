// `aislebench report RUN.csv [OTHER.csv...] -o DIR [--replay K,...]`: one HTML page,
// DIR/index.html, that opens offline: per configuration the distributions of the metrics, for
// several runs the comparison against the first with rliable's summaries, the planner x smoother
// table, the episode table and animated replays of episodes re-simulated from their seeds, each
// in a side file DIR/replays/R-C-E.js the page loads when the episode is opened (or embedded).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <system_error>

#include "analysis/compare/run_compare.hpp"
#include "analysis/report/replay_files.hpp"
#include "analysis/report/replay_json.hpp"
#include "analysis/report/replay_source.hpp"
#include "analysis/report/report_data.hpp"
#include "analysis/report/report_page.hpp"
#include "robot/api/input_error.hpp"
#include "sim/episode/episode.hpp"
#include "sim/score/metrics.hpp"
#include "tool/commands.hpp"
#include "tool/python_plugins.hpp"

namespace ab::cli {
namespace {

struct ReportArgs {
  std::vector<std::string> runs;
  std::string output;
  std::vector<std::string> replay;  // empty: the default selection
  int worst = 5;
  int max_replays = 20;   // per run, of the default selection
  int embed_replays = 0;  // in the page; the others are side files
  bool no_replays = false;
  bool force = false;
};

// Why a re-simulated episode is not the one the run wrote ("" when its status and the measured
// values of blocks_collected and sim_time_s agree to the CSV's printed digits).
std::string rowMismatch(const RunTable& run, const RunRow& row, const EpisodeRow& again) {
  const std::string status(statusName(again.status));
  if (status != row.status) return "status " + status + ", the run wrote " + row.status;
  for (const char* name : {"blocks_collected", "sim_time_s"}) {
    const int column = run.metricColumn(name), index = metricIndex(name);
    if (column < 0 || index < 0) continue;
    const double written = row.values[static_cast<std::size_t>(column)];
    const double now = again.metrics[static_cast<std::size_t>(index)];
    if (std::isnan(written)) continue;  // rows that did not end ok carry no values
    const int decimals = metricRegistry()[static_cast<std::size_t>(index)].decimals;
    if (std::fabs(written - now) > 0.51 * std::pow(10.0, -decimals))
      return std::string(name) + " " + std::to_string(now) + ", the run wrote " +
             std::to_string(written);
  }
  return "";
}

// Why the default selection left cut-short rows of `run` out ("" when it did not).
std::string cappedNote(const ReportArgs& args, const RunTable& run,
                       const std::vector<std::size_t>& rows) {
  std::size_t cut = 0, chosen = 0;
  for (const RunRow& r : run.rows) cut += r.status != "ok";
  for (std::size_t r : rows) chosen += run.rows[r].status != "ok";
  if (chosen == cut) return "";
  return run.path + ": " + std::to_string(cut - chosen) + " of its " + std::to_string(cut) +
         " timeouts and errors not replayed (at most --max-replays " +
         std::to_string(args.max_replays) +
         " episodes per run by default); name them with --replay C:K";
}

// Re-simulates the selected episodes of run `index`; each replay goes to its side file (or, while
// `embed_left` lasts, into the page) as soon as it is made, so one is in memory at a time.
void addReplays(const ReportArgs& args, std::size_t index, ReportInput& input,
                std::size_t& embed_left) {
  const RunTable& run = input.runs[index];
  const std::vector<std::size_t> rows =
      args.replay.empty() ? defaultReplayRows(run, static_cast<std::size_t>(args.worst),
                                              static_cast<std::size_t>(args.max_replays))
                          : selectReplayRows(run, args.replay);
  if (args.replay.empty())
    if (const std::string note = cappedNote(args, run, rows); !note.empty()) {
      input.notes.push_back(note);
      std::cerr << "aislebench: note: " << note << "\n";
    }
  if (rows.empty()) return;
  ScenarioSet set;
  PluginRegistry registry;  // the plugins the run loaded, for as long as its episodes replay
  enablePythonPlugins(registry);
  try {
    set = scenarioOfRun(run.path, registry);
  } catch (const InputError& e) {
    if (!args.replay.empty()) throw;  // asked for by name: an error
    input.notes.push_back("no replays of " + run.path + ": " + e.what());
    std::cerr << "aislebench: note: no replays of " << run.path << ": " << e.what() << "\n";
    return;
  }
  for (std::size_t r : rows) {
    const RunRow& row = run.rows[r];
    const int config = std::stoi(row.config), episode = std::stoi(row.episode);
    if (config < 0 || static_cast<std::size_t>(config) >= set.configs.size()) continue;
    const Scenario& s = set.configs[static_cast<std::size_t>(config)];
    std::cerr << "aislebench: replaying " << run.path << " config " << config << " episode "
              << episode << "\n";
    EpisodeOutput ep = runEpisode(s, config, episode, true);
    if (std::to_string(ep.row.seed) != row.seed) {
      input.notes.push_back("replay of " + run.path + " config " + row.config + " episode " +
                            row.episode + " skipped: its seed is " + std::to_string(ep.row.seed) +
                            " now, the run wrote " + row.seed);
      continue;
    }
    if (const std::string why = rowMismatch(run, row, ep.row); !why.empty())
      input.notes.push_back("the replay of " + run.path + " config " + row.config + " episode " +
                            row.episode + " does not reproduce its row (" + why +
                            "): the scenario's robot settings or the tool changed since the run");
    const std::vector<Block> blocks = drawEpisodeSetup(s, ep.row.seed).blocks;
    const std::string key = replayKey(index, row.config, row.episode);
    input.replays[key] = storeReplay(args.output, key, replayFileName(index, config, episode),
                                     replayJson(s, ep.row, blocks, ep.trace), embed_left > 0);
    if (embed_left > 0) --embed_left;
  }
}

int reportCommand(const ReportArgs& args) {
  ReportInput input;
  for (const std::string& path : args.runs) input.runs.push_back(loadRun(path));
  for (std::size_t i = 1; i < input.runs.size(); ++i) {
    requireComparable(input.runs[0], input.runs[i], args.force);
    input.compared.push_back(compareRuns(input.runs[0], input.runs[i], {}));
  }
  std::error_code ec;
  std::filesystem::create_directories(args.output, ec);
  if (ec || !std::filesystem::is_directory(args.output))
    throw InputError(args.output, 0, "-o", "cannot create the output directory");
  clearReplayFiles(args.output);
  std::size_t embed_left = static_cast<std::size_t>(args.embed_replays);
  if (!args.no_replays)
    for (std::size_t i = 0; i < input.runs.size(); ++i) addReplays(args, i, input, embed_left);
  const std::filesystem::path file = std::filesystem::path(args.output) / "index.html";
  std::ofstream out(file, std::ios::binary);
  writeReportPage(out, reportData(input), input.replays);
  if (!out.flush()) throw InputError(file.string(), 0, "", "cannot write the report");
  std::cout << file.string() << "\n";
  return kExitOk;
}

}  // namespace

Command addReportCommand(CLI::App& app, const Context&) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* sub = app.add_subcommand(
      "report",
      "Write one offline HTML page for runs: plots, comparison with rliable summaries, episode "
      "table and replays re-simulated from the episodes' seeds");
  sub->add_option("runs", args->runs, "Run CSVs (the first is the reference)")->required();
  sub->add_option("-o,--output", args->output, "Folder for index.html")->required();
  sub->add_option("--replay", args->replay,
                  "Episodes to replay: K (episode K of every configuration) or C:K; default: the "
                  "--worst episodes by blocks collected and every error or timeout")
      ->delimiter(',')
      ->type_name("K|C:K,...");
  sub->add_option("--worst", args->worst, "Worst episodes replayed by default")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--max-replays", args->max_replays,
                  "Episodes per run the default selection re-simulates at most (the worst first, "
                  "then errors, then timeouts)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--embed-replays", args->embed_replays,
                  "Replays written into index.html itself (the first selected); the others are "
                  "side files in DIR/replays/ that the page loads when their episode is opened")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_flag("--no-replays", args->no_replays, "Re-simulate no episode");
  sub->add_flag("--force", args->force,
                "Compare runs even when their scenario digests or columns differ");
  return {sub, [args] { return reportCommand(*args); }};
}

}  // namespace ab::cli
