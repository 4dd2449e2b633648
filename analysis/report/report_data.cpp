// The report page's data; see report_data.hpp.
#include "analysis/report/report_data.hpp"

#include <cmath>
#include <filesystem>

#include "analysis/compare/compare_report.hpp"
#include "analysis/compare/metric_compare.hpp"

namespace ab {
namespace {

using nlohmann::json;

std::string betterName(Better b) {
  return b == Better::Higher ? "higher" : b == Better::Lower ? "lower" : "neither";
}

json metricJson(const std::string& name) {
  const MetricTraits t = metricTraits(name);
  const int i = metricIndex(name);
  const std::string definition =
      i < 0 ? (name == kStatusOkMetric ? "1 when the episode ended by itself (status ok)" : "")
            : std::string(metricRegistry()[static_cast<std::size_t>(i)].definition);
  return {{"name", name},
          {"unit", t.unit},
          {"better", betterName(t.better)},
          {"binary", t.binary},
          {"definition", definition}};
}

json runJson(const RunTable& run, std::size_t index) {
  json metrics = json::array();
  for (const std::string& m : run.metrics) metrics.push_back(metricJson(m));
  json rows = json::array();
  for (const RunRow& r : run.rows) {
    json values = json::array();
    for (double v : r.values) values.push_back(std::isfinite(v) ? json(v) : json(nullptr));
    rows.push_back({{"config", r.config},
                    {"params", r.params},
                    {"episode", r.episode},
                    {"seed", r.seed},
                    {"status", r.status},
                    {"message", r.message},
                    {"values", values}});
  }
  return {{"index", index},
          {"path", run.path},
          {"label", std::filesystem::path(run.path).stem().string()},
          {"digest", run.digest ? json(*run.digest) : json(nullptr)},
          {"parameters", run.parameters},
          {"metrics", metrics},
          {"rows", rows}};
}

}  // namespace

std::string replayKey(std::size_t run, const std::string& config, const std::string& episode) {
  return std::to_string(run) + ":" + config + ":" + episode;
}

json reportData(const ReportInput& input) {
  json runs = json::array();
  for (std::size_t i = 0; i < input.runs.size(); ++i) runs.push_back(runJson(input.runs[i], i));
  json compared = json::array();
  for (const RunComparison& c : input.compared)
    compared.push_back(json::parse(compareReport(c, ReportFormat::Json)));
  json replays = json::object();
  for (const auto& [key, replay] : input.replays)
    replays[key] = replay.file.empty() ? json{{"embedded", true}, {"bytes", replay.bytes}}
                                       : json{{"file", replay.file}, {"bytes", replay.bytes}};
  return {{"tool", "aislebench report"},
          {"runs", runs},
          {"comparisons", compared},
          {"replays", replays},
          {"notes", input.notes}};
}

}  // namespace ab
