// The scenario and the episodes of a report's replays; see replay_source.hpp.
#include "analysis/report/replay_source.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "batch/plugins/plugins.hpp"
#include "batch/results/file_io.hpp"
#include "batch/results/manifest.hpp"
#include "robot/api/input_error.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

// The values of `--set X` and `--set=X` in a run's command line, in order.
std::vector<std::string> setOptions(const std::vector<std::string>& argv) {
  std::vector<std::string> sets;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    if (argv[i] == "--set" && i + 1 < argv.size())
      sets.push_back(argv[++i]);
    else if (argv[i].rfind("--set=", 0) == 0)
      sets.push_back(argv[i].substr(6));
  }
  return sets;
}

bool isNumber(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The rows whose status is not ok, errors before timeouts (a crash says more than a slow run),
// each kind ordered by its rank within its configuration, then by file order.
std::vector<std::size_t> cutShortByPriority(const RunTable& run) {
  struct Key {
    bool timeout;
    std::size_t rank, row;
  };
  std::vector<Key> keys;
  std::map<std::pair<bool, std::string>, std::size_t> seen;  // (kind, config) -> rows so far
  for (std::size_t r = 0; r < run.rows.size(); ++r) {
    if (run.rows[r].status == "ok") continue;
    const bool timeout = run.rows[r].status != "error";
    keys.push_back({timeout, seen[{timeout, run.rows[r].config}]++, r});
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return std::tie(a.timeout, a.rank, a.row) < std::tie(b.timeout, b.rank, b.row);
  });
  std::vector<std::size_t> out;
  for (const Key& k : keys) out.push_back(k.row);
  return out;
}

}  // namespace

ScenarioSet scenarioOfRun(const std::string& csv_path, PluginRegistry& registry) {
  const std::string manifest = manifestPath(csv_path);
  if (!std::filesystem::exists(manifest))
    throw InputError(manifest, 0, "", "no manifest beside the run: its scenario is unknown");
  const nlohmann::json j = nlohmann::json::parse(readTextFile(manifest), nullptr, false);
  if (j.is_discarded() || !j.contains("scenario") || !j["scenario"].contains("source"))
    throw InputError(manifest, 0, "scenario.source", "missing from the manifest");
  std::string source = j["scenario"]["source"].get<std::string>();
  if (source.rfind("<built-in", 0) == 0) source.clear();
  LoadOptions load;
  if (j.contains("plugins") && j["plugins"].is_array())
    for (const nlohmann::json& p : j["plugins"]) {
      const std::string path = p.value("path", std::string());
      const std::string recorded_sha = p.value("sha256", std::string());
      if (fileSha256(path) != recorded_sha)
        throw InputError(manifest, 0, "plugins",
                         "the plugin " + path + " is not the build the run loaded (sha256 " +
                             recorded_sha + "): it changed since the run");
      registry.load(path);
    }
  registry.bind(load);
  if (j.contains("command_line"))
    for (const std::string& set : setOptions(j["command_line"].get<std::vector<std::string>>()))
      load.overrides.push_back(parseOverride(set));
  if (j.contains("seed") && j["seed"].is_number_unsigned())
    load.seed = j["seed"].get<std::uint64_t>();
  if (j.contains("episodes") && j["episodes"].is_number_integer())
    load.episodes = j["episodes"].get<int>();
  ScenarioSet set = loadScenario(source, load);
  const std::string recorded = j["scenario"].value("digest", std::string());
  if (set.digest != recorded)
    throw InputError(manifest, 0, "scenario.digest",
                     "the run recorded digest " + recorded + " but " +
                         (source.empty() ? std::string("the built-in store") : source) +
                         " now loads as " + set.digest + ": it changed since the run");
  return set;
}

std::vector<std::size_t> defaultReplayRows(const RunTable& run, std::size_t worst,
                                           std::size_t limit) {
  std::vector<std::size_t> ok, out;
  const int blocks = run.metricColumn("blocks_collected");
  for (std::size_t r = 0; r < run.rows.size(); ++r)
    if (run.rows[r].status == "ok" && blocks >= 0 &&
        std::isfinite(run.rows[r].values[static_cast<std::size_t>(blocks)]))
      ok.push_back(r);
  std::stable_sort(ok.begin(), ok.end(), [&](std::size_t a, std::size_t b) {
    return run.rows[a].values[static_cast<std::size_t>(blocks)] <
           run.rows[b].values[static_cast<std::size_t>(blocks)];
  });
  ok.resize(std::min({ok.size(), worst, limit}));
  std::sort(ok.begin(), ok.end());
  out = ok;
  std::vector<std::size_t> cut = cutShortByPriority(run);
  cut.resize(std::min(cut.size(), limit - out.size()));
  std::sort(cut.begin(), cut.end());
  out.insert(out.end(), cut.begin(), cut.end());
  return out;
}

std::vector<std::size_t> selectReplayRows(const RunTable& run,
                                          const std::vector<std::string>& items) {
  std::vector<std::size_t> out;
  for (const std::string& item : items) {
    const std::size_t colon = item.find(':');
    const std::string config = colon == std::string::npos ? "" : item.substr(0, colon);
    const std::string episode = colon == std::string::npos ? item : item.substr(colon + 1);
    if (!isNumber(episode) || (colon != std::string::npos && !isNumber(config)))
      throw InputError("--replay", 0, "", "'" + item + "' is not K or C:K (episode K of config C)");
    std::size_t found = 0;
    for (std::size_t r = 0; r < run.rows.size(); ++r)
      if (std::stoll(run.rows[r].episode) == std::stoll(episode) &&
          (config.empty() || std::stoll(run.rows[r].config) == std::stoll(config))) {
        ++found;
        if (std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
      }
    if (found == 0)
      throw InputError("--replay", 0, "", "'" + item + "' matches no row of " + run.path);
  }
  return out;
}

}  // namespace ab
