// Reading result CSVs and manifests for compare/check/report; see run_table.hpp.
#include "analysis/compare/run_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "batch/results/file_io.hpp"
#include "batch/results/manifest.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

double parseCell(const std::string& text, const CsvTable& csv, int line, const std::string& col) {
  if (text.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || std::isnan(value))
    throw InputError(csv.source, line, col, "'" + text + "' is not a number");
  return value;
}

std::string joinLines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& line : lines) s += "\n  " + line;
  return s;
}

}  // namespace

int RunTable::metricColumn(const std::string& name) const {
  const auto it = std::find(metrics.begin(), metrics.end(), name);
  return it == metrics.end() ? -1 : static_cast<int>(it - metrics.begin());
}

RunTable runFromCsv(const CsvTable& csv, std::optional<std::string> digest) {
  RunTable table;
  table.path = csv.source;
  table.digest = std::move(digest);
  const std::size_t config = csv.requireColumn("config");
  const std::size_t episode = csv.requireColumn("episode");
  const std::size_t seed = csv.requireColumn("seed");
  const std::size_t status = csv.requireColumn("status");
  if (!(config < episode && episode < seed && seed < status))
    throw InputError(csv.source, 1, "", "expected columns config, ..., episode, seed, status");
  const int message = csv.columnIndex("message");
  const std::size_t metric_end =
      message < 0 ? csv.header.size() : static_cast<std::size_t>(message);
  for (std::size_t c = config + 1; c < episode; ++c) table.parameters.push_back(csv.header[c]);
  table.metrics.push_back(kStatusOkMetric);
  for (std::size_t c = status + 1; c < metric_end; ++c) table.metrics.push_back(csv.header[c]);

  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const std::vector<std::string>& cells = csv.rows[r];
    RunRow row;
    row.line = csv.lines[r];
    row.params.assign(cells.begin() + static_cast<long>(config) + 1,
                      cells.begin() + static_cast<long>(episode));
    row.config = cells[config];
    row.episode = cells[episode];
    row.seed = cells[seed];
    row.status = cells[status];
    if (message >= 0) row.message = cells[static_cast<std::size_t>(message)];
    const bool ok = row.status == "ok";
    row.values.push_back(ok ? 1.0 : 0.0);
    for (std::size_t c = status + 1; c < metric_end; ++c) {
      const double value = parseCell(cells[c], csv, row.line, csv.header[c]);
      row.values.push_back(ok ? value : std::numeric_limits<double>::quiet_NaN());
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

RunTable loadRun(const std::string& path) {
  const CsvTable csv = readCsvFile(path);
  std::optional<std::string> digest;
  std::vector<std::pair<std::string, std::string>> plugins;
  const std::string manifest = manifestPath(path);
  if (std::filesystem::exists(manifest)) {
    const nlohmann::json j = nlohmann::json::parse(readTextFile(manifest), nullptr, false);
    if (j.is_discarded()) throw InputError(manifest, 0, "", "not valid JSON");
    if (!j.contains("scenario") || !j["scenario"].is_object() ||
        !j["scenario"].contains("digest") || !j["scenario"]["digest"].is_string())
      throw InputError(manifest, 0, "scenario.digest", "missing from the manifest");
    digest = j["scenario"]["digest"].get<std::string>();
    if (j.contains("plugins") && j["plugins"].is_array())
      for (const nlohmann::json& p : j["plugins"])
        if (p.is_object() && p.contains("path") && p.contains("sha256"))
          plugins.emplace_back(
              std::filesystem::path(p["path"].get<std::string>()).filename().string(),
              p["sha256"].get<std::string>());
  }
  RunTable table = runFromCsv(csv, digest);
  table.plugins = std::move(plugins);
  return table;
}

std::vector<RowGroup> groupRows(const RunTable& table, const std::vector<std::string>& columns) {
  std::vector<std::size_t> indices;
  for (const std::string& column : columns) {
    const auto it = std::find(table.parameters.begin(), table.parameters.end(), column);
    indices.push_back(static_cast<std::size_t>(it - table.parameters.begin()));
  }
  std::vector<RowGroup> groups;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    std::vector<std::string> key;
    for (std::size_t i : indices) key.push_back(table.rows[r].params.at(i));
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const RowGroup& g) { return g.key == key; });
    if (it == groups.end()) it = groups.insert(groups.end(), RowGroup{key, {}});
    it->rows.push_back(r);
  }
  return groups;
}

std::vector<std::string> incompatibilities(const RunTable& base, const RunTable& candidate) {
  std::vector<std::string> problems;
  if (base.digest && candidate.digest && *base.digest != *candidate.digest)
    problems.push_back("scenario digests differ (" + *base.digest + " in " + base.path + ", " +
                       *candidate.digest + " in " + candidate.path +
                       "): the runs measured different tasks");
  // The same plugin library (by file name) in both runs, built differently: its components may
  // not be the ones that were measured before.
  for (const auto& [name, sha] : base.plugins)
    for (const auto& [other, other_sha] : candidate.plugins)
      if (name == other && sha != other_sha)
        problems.push_back("plugin " + name + " differs between the runs (sha256 " +
                           sha.substr(0, 12) + "... in " + base.path + ", " +
                           other_sha.substr(0, 12) + "... in " + candidate.path + ")");
  auto list = [](const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
    return s.empty() ? std::string("none") : s;
  };
  if (base.parameters != candidate.parameters)
    problems.push_back("swept parameter columns differ (" + list(base.parameters) + " vs " +
                       list(candidate.parameters) + ")");
  if (base.metrics != candidate.metrics)
    problems.push_back("metric columns differ (" + list(base.metrics) + " vs " +
                       list(candidate.metrics) + ")");
  return problems;
}

void requireComparable(const RunTable& base, const RunTable& candidate, bool force) {
  const std::vector<std::string> problems = incompatibilities(base, candidate);
  if (problems.empty() || force) return;
  throw InputError(candidate.path, 0, "",
                   "cannot compare with " + base.path + ":" + joinLines(problems) +
                       "\n  (--force compares them anyway)");
}

}  // namespace ab
