// The threshold file of `aislebench check`: per metric, absolute bounds on the mean, median or
// rate of a run, and relative bounds against a baseline run.
//
//   alpha: 0.01                 # optional, default significance level of relative bounds
//   metrics:
//     drift_final_m: {mean_max: 0.05, max_increase_pct: 25}
//     waypoints_reached: {median_min: 9}
//     status_ok: {rate_min: 1}
//     ate_rmse_m: {max_increase_pct: 10, alpha: 0.001}
//
// A rate is the fraction of measured episodes whose value is not zero (for 0/1 metrics: the
// success rate; for counts such as collisions: the share of episodes with any).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ab {

enum class BoundKind {
  MeanMin,
  MeanMax,
  MedianMin,
  MedianMax,
  RateMin,
  RateMax,
  MaxIncreasePct,
  MaxDecreasePct
};

// The YAML key of a bound (mean_min, ..., max_decrease_pct).
std::string_view boundKey(BoundKind kind);
bool isRelative(BoundKind kind);

struct Bound {
  BoundKind kind;
  double value = 0.0;
  int line = 0;  // 1-based line of the key in the threshold file
};

struct MetricThresholds {
  std::string metric;
  double alpha = 0.05;  // for relative bounds
  std::vector<Bound> bounds;
  int line = 0;
};

struct Thresholds {
  std::string source;
  std::vector<MetricThresholds> metrics;  // in file order
  bool needsBaseline() const;
};

// Parses the file's text. Every error is an InputError naming source, line and key: YAML syntax,
// an unknown top-level key, a metric not in the registry (status_ok is allowed), an unknown
// bound key, a value that is not a number, alpha outside (0, 1), a negative percentage, a rate
// outside [0, 1], a min above its max, or a metric without bounds.
Thresholds parseThresholds(const std::string& text, const std::string& source);

Thresholds loadThresholds(const std::string& path);

}  // namespace ab
