// `aislebench check`: every bound of a threshold file evaluated on every configuration of a run.
// Absolute bounds hold or fail on the run's own statistic; a relative bound fails only when the
// change against the baseline crosses it AND the paired (or unpaired) test finds the change
// significant at the metric's alpha, so noise does not fail CI.
#pragma once

#include <string>
#include <vector>

#include "analysis/compare/metric_compare.hpp"
#include "analysis/compare/run_table.hpp"
#include "analysis/compare/thresholds.hpp"

namespace ab {

struct CheckResult {
  std::string metric;
  std::string bound;   // the bound's key, e.g. "mean_max"
  std::string config;  // configuration label ("all rows" without swept parameters)
  bool passed = false;
  std::string message;  // what was measured against what
};

// Throws InputError (naming the threshold file's line) when a metric is not a column of the run,
// or when relative bounds are given without a baseline. `baseline` may be null.
std::vector<CheckResult> runChecks(const RunTable& run, const Thresholds& thresholds,
                                   const RunTable* baseline, const CompareSettings& settings);

bool allPassed(const std::vector<CheckResult>& results);

// A readable summary: one aligned line per check and a closing count.
std::string checkSummary(const std::vector<CheckResult>& results);

// Median of finite values (mean of the middle two for an even count); the values are copied.
double median(std::vector<double> values);

}  // namespace ab
