// The result CSV writer; see result_csv.hpp for the format.
#include "batch/results/result_csv.hpp"

#include <cmath>
#include <cstdio>

#include "sim/score/metrics.hpp"

namespace ab {

std::string formatMetric(double value, int decimals) {
  if (std::isnan(value)) return "";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s;
  if (n >= 0 && static_cast<std::size_t>(n) < sizeof buf) {
    s.assign(buf, static_cast<std::size_t>(n));
  } else {  // |value| beyond ~1e500 digits cannot happen for doubles; be safe anyway
    s.resize(static_cast<std::size_t>(n) + 1);
    std::snprintf(s.data(), s.size(), "%.*f", decimals, value);
    s.resize(static_cast<std::size_t>(n));
  }
  // -0.0 and tiny negatives print as "-0.000"; one spelling of zero keeps compare and diff clean.
  if (!s.empty() && s[0] == '-' && s.find_first_not_of("0.", 1) == std::string::npos) s.erase(0, 1);
  return s;
}

std::string csvField(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string s = "\"";
  for (const char c : text) {
    if (c == '"') s += '"';
    s += c;
  }
  s += '"';
  return s;
}

std::vector<std::string> resultColumns(const std::vector<std::string>& swept_keys) {
  std::vector<std::string> columns = {"config"};
  columns.insert(columns.end(), swept_keys.begin(), swept_keys.end());
  for (const char* fixed : {"episode", "seed", "status"}) columns.emplace_back(fixed);
  for (const MetricInfo& m : metricRegistry()) columns.emplace_back(m.name);
  columns.emplace_back("message");
  return columns;
}

std::string csvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) line += ',';
    line += csvField(cells[i]);
  }
  return line;
}

std::vector<std::string> resultCells(const EpisodeRow& row, const Scenario& config,
                                     const std::vector<std::string>& swept_keys) {
  std::vector<std::string> cells = {std::to_string(row.config)};
  for (const std::string& key : swept_keys) {
    std::string value;  // looked up by key: the column order is the set's, not the config's
    for (const auto& [k, v] : config.swept)
      if (k == key) value = v;
    cells.push_back(std::move(value));
  }
  cells.push_back(std::to_string(row.episode));
  cells.push_back(std::to_string(row.seed));
  cells.emplace_back(statusName(row.status));
  const auto registry = metricRegistry();
  for (std::size_t i = 0; i < registry.size(); ++i)
    cells.push_back(i < row.metrics.size() ? formatMetric(row.metrics[i], registry[i].decimals)
                                           : std::string());
  cells.push_back(row.message);
  return cells;
}

std::string resultCsv(const ScenarioSet& set, const std::vector<EpisodeRow>& rows) {
  std::string text = csvLine(resultColumns(set.swept_keys)) + "\n";
  for (const EpisodeRow& row : rows)
    text += csvLine(resultCells(row, set.configs[static_cast<std::size_t>(row.config)],
                                set.swept_keys)) +
            "\n";
  return text;
}

}  // namespace ab
