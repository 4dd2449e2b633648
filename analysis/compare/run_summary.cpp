// Per-configuration summary of one run; see run_summary.hpp.
#include "analysis/compare/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "analysis/compare/check.hpp"
#include "analysis/compare/text_table.hpp"
#include "batch/results/result_csv.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool withMedian(const std::string& metric) { return metric == "path_ratio"; }

MetricSummary summarizeValues(std::vector<double> values) {
  MetricSummary s;
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }),
               values.end());
  s.measured = values.size();
  if (values.empty()) {
    s.mean = s.median = kNaN;
    return s;
  }
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  s.median = median(std::move(values));
  return s;
}

// Five significant digits reads well for ratios and rates; large counts get all their digits.
std::string cell(double value, const std::string& empty) {
  if (std::isnan(value)) return empty;
  return formatNumber(std::abs(value) >= 1e5 ? "%.0f" : "%.5g", value);
}

// With `markdown`, a mean over fewer rows than the configuration has reads "1.3 (n=3)"; the CSV
// has a "<metric> n" column instead.
std::vector<std::vector<std::string>> tableRows(const RunSummary& s, const std::string& empty,
                                                bool markdown) {
  std::vector<std::string> header = s.parameters;
  for (const char* count : {"ok", "timeout", "error"}) header.emplace_back(count);
  for (const std::string& m : s.metrics) {
    header.push_back(m + " mean");
    if (withMedian(m)) header.push_back(m + " median");
    if (!markdown) header.push_back(m + " n");
  }
  std::vector<std::vector<std::string>> rows{header};
  for (const ConfigSummary& c : s.configs) {
    std::vector<std::string> row = c.key;
    for (std::size_t count : {c.ok, c.timeout, c.error}) row.push_back(std::to_string(count));
    const std::size_t all = c.ok + c.timeout + c.error;
    for (std::size_t i = 0; i < s.metrics.size(); ++i) {
      const MetricSummary& m = c.metrics[i];
      std::string mean = cell(m.mean, empty);
      if (markdown && m.measured > 0 && m.measured < all)
        mean += " (n=" + std::to_string(m.measured) + ")";
      row.push_back(mean);
      if (withMedian(s.metrics[i])) row.push_back(cell(m.median, empty));
      if (!markdown) row.push_back(std::to_string(m.measured));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

bool anyPartial(const RunSummary& s) {
  for (const ConfigSummary& c : s.configs)
    for (const MetricSummary& m : c.metrics)
      if (m.measured < c.ok + c.timeout + c.error) return true;
  return false;
}

bool measuredAnywhere(const RunTable& table, int column) {
  if (column < 0) return false;
  for (const RunRow& row : table.rows)
    if (!std::isnan(row.values[static_cast<std::size_t>(column)])) return true;
  return false;
}

}  // namespace

std::vector<std::string> defaultSummaryMetrics(const RunTable& table) {
  // By area: mission, drift, waypoint tracking, UMBmark, map, vision, planning. A run measures
  // only the areas its mission and sensors exercise; the others are empty columns.
  static const char* const kPreferred[] = {
      "blocks_collected",     "blocks_total", "grasp_failures",     "sim_time_s",
      "drift_final_m",        "ate_rmse_m",   "cross_track_rmse_m", "umbmark_emax_syst_m",
      "map_accuracy",         "map_coverage", "detections_tp",      "detections_fp",
      "block_loc_err_mean_m", "path_ratio",   "plan_failures"};
  std::vector<std::string> metrics;
  for (const char* name : kPreferred)
    if (measuredAnywhere(table, table.metricColumn(name))) metrics.emplace_back(name);
  return metrics;
}

RunSummary summarizeRun(const RunTable& table, const std::vector<std::string>& metrics) {
  std::vector<int> columns;
  for (const std::string& m : metrics) {
    const int c = table.metricColumn(m);
    if (c < 0)
      throw InputError(table.path, 0, "--metrics",
                       "unknown metric '" + m + "': the run has no such column");
    columns.push_back(c);
  }
  RunSummary s;
  s.parameters = table.parameters;
  s.metrics = metrics;
  for (const RowGroup& g : groupRows(table, table.parameters)) {
    ConfigSummary c;
    c.key = g.key;
    for (std::size_t r : g.rows) {
      const std::string& status = table.rows[r].status;
      (status == "ok" ? c.ok : status == "timeout" ? c.timeout : c.error) += 1;
    }
    for (int column : columns) {
      std::vector<double> values;
      for (std::size_t r : g.rows)
        values.push_back(table.rows[r].values[static_cast<std::size_t>(column)]);
      c.metrics.push_back(summarizeValues(std::move(values)));
    }
    s.configs.push_back(std::move(c));
  }
  return s;
}

std::string summaryMarkdown(const RunSummary& summary) {
  const std::vector<std::vector<std::string>> rows = tableRows(summary, "-", true);
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out += markdownRow(rows[r]);
    if (r == 0) out += markdownRow(std::vector<std::string>(rows[0].size(), "---"));
  }
  if (anyPartial(summary))
    out +=
        "\n(n=K): the mean of the K rows that measured the metric; timeout and error rows "
        "measure nothing (they are counted in their own columns) and some metrics exist only "
        "in some episodes.\n";
  return out;
}

std::string summaryCsv(const RunSummary& summary) {
  std::string out;
  for (const std::vector<std::string>& row : tableRows(summary, "", false))
    out += csvLine(row) + "\n";
  return out;
}

}  // namespace ab
