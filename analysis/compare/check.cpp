// Evaluating threshold files; see check.hpp.
#include "analysis/compare/check.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "analysis/compare/run_compare.hpp"
#include "analysis/compare/text_table.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

std::vector<std::pair<std::string, std::string>> labelPairs(const std::vector<std::string>& cols,
                                                            const std::vector<std::string>& key) {
  std::vector<std::pair<std::string, std::string>> config;
  for (std::size_t i = 0; i < cols.size(); ++i) config.emplace_back(cols[i], key[i]);
  return config;
}

std::string num(double v) { return formatNumber("%.4g", v); }

CheckResult absoluteCheck(const Bound& bound, const std::vector<double>& values) {
  CheckResult r;
  if (values.empty()) {
    r.message = "no measured values";
    return r;
  }
  double statistic = 0.0;
  std::string name;
  switch (bound.kind) {
    case BoundKind::MeanMin:
    case BoundKind::MeanMax:
      statistic =
          std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
      name = "mean";
      break;
    case BoundKind::MedianMin:
    case BoundKind::MedianMax:
      statistic = median(values);
      name = "median";
      break;
    default:
      statistic = static_cast<double>(std::count_if(values.begin(), values.end(),
                                                    [](double v) { return v != 0.0; })) /
                  static_cast<double>(values.size());
      name = "rate";
  }
  const bool is_min = bound.kind == BoundKind::MeanMin || bound.kind == BoundKind::MedianMin ||
                      bound.kind == BoundKind::RateMin;
  r.passed = is_min ? statistic >= bound.value : statistic <= bound.value;
  const char* op = r.passed ? (is_min ? " >= " : " <= ") : (is_min ? " < " : " > ");
  r.message = name + " " + num(statistic) + op + num(bound.value) +
              " (n=" + std::to_string(values.size()) + ")";
  return r;
}

CheckResult relativeCheck(const Bound& bound, const MetricComparison& c, double alpha) {
  CheckResult r;
  if (c.verdict == Verdict::NotComparable) {
    r.message = "not comparable with the baseline: " + c.note;
    return r;
  }
  const bool increase = bound.kind == BoundKind::MaxIncreasePct;
  const double pct = c.rel_change * 100.0;
  const bool crossed = increase ? pct > bound.value : pct < -bound.value;
  const bool significant = c.p_value < alpha;
  r.passed = !(crossed && significant);
  r.message =
      "mean " + num(c.candidate_mean) + " vs baseline " + num(c.base_mean) + ": " +
      (std::isinf(pct) ? std::string(pct > 0 ? "+inf" : "-inf") : formatNumber("%+.1f", pct)) +
      "% (limit " + (increase ? "+" : "-") + num(bound.value) +
      "%), p=" + formatNumber("%.3g", c.p_value) + " (" + testName(c.test) + ", " +
      (c.paired ? std::to_string(c.n_base) + " pairs" : "unpaired") + ", alpha " + num(alpha) + ")";
  if (crossed && !significant) r.message += ": not significant";
  if (!crossed) r.message += ": within the limit";
  return r;
}

std::vector<std::string> commonParameters(const RunTable& run, const RunTable* baseline) {
  if (!baseline) return run.parameters;
  std::vector<std::string> common;
  for (const std::string& p : run.parameters)
    if (std::find(baseline->parameters.begin(), baseline->parameters.end(), p) !=
        baseline->parameters.end())
      common.push_back(p);
  return common;
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<CheckResult> runChecks(const RunTable& run, const Thresholds& thresholds,
                                   const RunTable* baseline, const CompareSettings& settings) {
  if (thresholds.needsBaseline() && !baseline)
    throw InputError(thresholds.source, 0, "",
                     "has relative bounds (max_increase_pct/max_decrease_pct): give --baseline");
  for (const MetricThresholds& m : thresholds.metrics) {
    if (run.metricColumn(m.metric) < 0)
      throw InputError(thresholds.source, m.line, m.metric, "is not a column of " + run.path);
    if (baseline && baseline->metricColumn(m.metric) < 0)
      throw InputError(thresholds.source, m.line, m.metric, "is not a column of " + baseline->path);
  }
  const std::vector<std::string> columns = commonParameters(run, baseline);
  const std::vector<RowGroup> groups = groupRows(run, columns);
  const std::vector<RowGroup> base_groups =
      baseline ? groupRows(*baseline, columns) : std::vector<RowGroup>{};

  std::vector<CheckResult> results;
  for (const RowGroup& group : groups) {
    const std::string label = configLabel(labelPairs(columns, group.key));
    const auto base_group = std::find_if(base_groups.begin(), base_groups.end(),
                                         [&](const RowGroup& g) { return g.key == group.key; });
    for (const MetricThresholds& m : thresholds.metrics) {
      const int column = run.metricColumn(m.metric);
      const std::vector<SeededValue> seeded = seededValues(run, group.rows, column);
      std::vector<double> values;
      for (const SeededValue& v : seeded)
        if (!std::isnan(v.value)) values.push_back(v.value);
      for (const Bound& bound : m.bounds) {
        CheckResult r;
        if (!isRelative(bound.kind)) {
          r = absoluteCheck(bound, values);
        } else if (base_group == base_groups.end()) {
          r.message = "the baseline has no rows for this configuration";
        } else {
          CompareSettings s = settings;
          s.alpha = m.alpha;
          const std::vector<SeededValue> base_values =
              seededValues(*baseline, base_group->rows, baseline->metricColumn(m.metric));
          r = relativeCheck(bound, compareMetric(metricTraits(m.metric), base_values, seeded, s),
                            m.alpha);
        }
        r.metric = m.metric;
        r.bound = std::string(boundKey(bound.kind)) + " " + num(bound.value);
        r.config = label;
        results.push_back(std::move(r));
      }
    }
  }
  return results;
}

bool allPassed(const std::vector<CheckResult>& results) {
  return std::all_of(results.begin(), results.end(), [](const CheckResult& r) { return r.passed; });
}

std::string checkSummary(const std::vector<CheckResult>& results) {
  std::vector<std::vector<std::string>> rows = {
      {"result", "metric", "bound", "config", "measured"}};
  std::size_t failed = 0;
  for (const CheckResult& r : results) {
    if (!r.passed) ++failed;
    rows.push_back({r.passed ? "ok" : "FAIL", r.metric, r.bound, r.config, r.message});
  }
  return alignedTable(rows) + "\n" + std::to_string(failed) + " of " +
         std::to_string(results.size()) + " checks failed\n";
}

}  // namespace ab
