// Manifest and timing JSON; see manifest.hpp. ordered_json keeps the keys in writing order.
#include "batch/results/manifest.hpp"

#include <sys/resource.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/score/metrics.hpp"

namespace ab {

std::string manifestPath(const std::string& csv_path) { return csv_path + ".json"; }
std::string timingPath(const std::string& csv_path) { return csv_path + ".timing.json"; }

std::string manifestText(const RunManifest& run, const ScenarioSet& set) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["tool"] = "aislebench";
  j["version"] = run.build.tool_version;
  j["git_commit"] = run.build.git_commit;
  j["compiler"] = run.build.compiler;
  ordered_json libs = ordered_json::object();
  for (const auto& [name, version] : run.build.libraries) libs[name] = version;
  j["libraries"] = libs;
  j["scenario"] = {{"source", set.source}, {"digest", set.digest}};

  // seed and episodes are the file's (or -n/--seed's); a matrix may still sweep them per
  // config, so every config also records its own.
  if (!set.configs.empty()) {
    j["seed"] = set.configs.front().seed;
    j["episodes"] = set.configs.front().episodes;
  }
  j["swept_keys"] = set.swept_keys;
  ordered_json configs = ordered_json::array();
  for (std::size_t c = 0; c < set.configs.size(); ++c) {
    const Scenario& config = set.configs[c];
    ordered_json swept = ordered_json::object();
    for (const auto& [key, value] : config.swept) swept[key] = value;
    configs.push_back({{"config", c},
                       {"name", config.name},
                       {"seed", config.seed},
                       {"episodes", config.episodes},
                       {"swept", swept}});
  }
  j["configs"] = configs;
  ordered_json metrics = ordered_json::array();
  for (const MetricInfo& m : metricRegistry()) metrics.push_back(std::string(m.name));
  j["metrics"] = metrics;
  j["command_line"] = run.command_line;
  if (run.selection.shard.count > 1)
    j["shard"] = {{"index", run.selection.shard.index}, {"count", run.selection.shard.count}};
  else
    j["shard"] = nullptr;
  if (run.selection.episode)
    j["episode"] = *run.selection.episode;
  else
    j["episode"] = nullptr;
  j["rows"] = run.rows;
  // Only runs that loaded plugins carry the key, so built-in runs' manifests stay as they were.
  if (!run.plugins.empty()) {
    nlohmann::json plugins = nlohmann::json::array();
    for (const LoadedPlugin& p : run.plugins)
      plugins.push_back({{"path", p.path},
                         {"sha256", p.sha256},
                         {"version", p.version},
                         {"components", p.components}});
    j["plugins"] = plugins;
  }
  if (!run.controllers.empty()) {
    nlohmann::json controllers = nlohmann::json::array();
    for (const LoadedPlugin& c : run.controllers)
      controllers.push_back({{"path", c.path}, {"sha256", c.sha256}, {"started_as", c.version}});
    j["controllers"] = controllers;
  }
  if (!run.batch_key.empty()) j["batch_key"] = run.batch_key;
  return j.dump(2) + "\n";
}

std::vector<LoadedPlugin> recordedControllers(const ScenarioSet& set) {
  std::vector<LoadedPlugin> out;
  for (const Scenario& config : set.configs) {
    if (config.program.name != "webots") continue;
    const std::string path = config.program.params.text("controller");
    bool seen = false;
    for (const LoadedPlugin& c : out) seen = seen || c.path == path;
    if (seen || path.empty()) continue;
    LoadedPlugin c;
    c.path = path;
    c.sha256 = fileSha256(path);
    const bool python = path.size() > 3 && path.compare(path.size() - 3, 3, ".py") == 0;
    c.version = python ? "python3" : "executable";
    out.push_back(std::move(c));
  }
  return out;
}

std::string manifestBatchKey(const std::string& manifest_text) {
  const nlohmann::json j = nlohmann::json::parse(manifest_text, nullptr, false);
  if (!j.is_object() || !j.contains("batch_key") || !j["batch_key"].is_string()) return "";
  return j["batch_key"].get<std::string>();
}

double totalSimTime(const std::vector<EpisodeRow>& rows) {
  const int i = metricIndex("sim_time_s");
  double sum = 0.0;
  if (i < 0) return sum;
  for (const EpisodeRow& row : rows)
    if (static_cast<std::size_t>(i) < row.metrics.size() && std::isfinite(row.metrics[i]))
      sum += row.metrics[i];
  return sum;
}

RunTiming withCpuTimes(RunTiming timing) {
  const auto seconds = [](int who) {
    rusage u{};
    getrusage(who, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
  };
  timing.cpu_s = seconds(RUSAGE_SELF);
  timing.children_cpu_s = seconds(RUSAGE_CHILDREN);
  return timing;
}

std::string timingText(const RunTiming& timing) {
  nlohmann::ordered_json j;
  j["wall_s"] = timing.wall_s;
  j["episodes"] = timing.episodes;
  j["sim_s"] = timing.sim_s;
  const bool any = timing.wall_s > 0.0;
  j["episodes_per_s"] = any ? timing.episodes / timing.wall_s : 0.0;
  j["sim_s_per_wall_s"] = any ? timing.sim_s / timing.wall_s : 0.0;
  // CPU time of the tool and of the processes it started and waited for (Webots controllers,
  // worker processes), for the speed benchmarks; 0 when not measured.
  j["cpu_s"] = timing.cpu_s;
  j["children_cpu_s"] = timing.children_cpu_s;
  return j.dump(2) + "\n";
}

}  // namespace ab
