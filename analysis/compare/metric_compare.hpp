// Comparing one metric of one configuration between a base and a candidate run: the paired test
// where seeds match (McNemar exact for 0/1 metrics, Wilcoxon signed-rank + paired bootstrap for
// continuous ones), else the unpaired one (Fisher exact / Mann–Whitney U + bootstrap), and a
// verdict that needs both significance and a change larger than the practical band.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/compare/bootstrap.hpp"
#include "analysis/compare/count_tests.hpp"
#include "sim/score/metrics.hpp"

namespace ab {

enum class Verdict { Better, Worse, NoChange, Changed, NotComparable };
enum class TestKind { None, Wilcoxon, MannWhitney, McNemar, Fisher };

std::string verdictName(Verdict verdict);  // better, worse, no change, changed, not comparable
std::string testName(TestKind test);       // wilcoxon, mann-whitney, mcnemar, fisher, none

struct CompareSettings {
  double alpha = 0.05;    // significance level of the two-sided tests
  double band_pct = 5.0;  // practical band: |relative change| must exceed it to be a change
  BootstrapSettings bootstrap;
};

// Throws InputError naming --alpha (outside (0, 1)) or --band (negative).
void requireValidSettings(const CompareSettings& settings);

// What the comparison knows about a metric (from the registry, or defaults for unknown columns).
struct MetricTraits {
  std::string name;
  std::string unit;
  Better better = Better::Neither;
  int decimals = 6;
  bool binary = false;  // a 0/1 outcome: compared as a rate
};

// Traits from the registry; status_ok and unit "bool" metrics are binary. Unknown names get
// Better::Neither and 6 decimals.
MetricTraits metricTraits(const std::string& name);

// One measured value with the seed of the episode it came from; NaN values are skipped.
struct SeededValue {
  std::string seed;
  double value = 0.0;
};

struct MetricComparison {
  MetricTraits traits;
  TestKind test = TestKind::None;
  bool paired = false;
  std::size_t n_base = 0, n_candidate = 0;       // values used (pairs count once on each side)
  double base_mean = 0.0, candidate_mean = 0.0;  // rates for binary metrics
  Interval base_ci, candidate_ci;  // Wilson intervals for rates; [mean, mean] otherwise
  double diff = 0.0;               // candidate - base (of means or rates)
  Interval diff_ci;                // 95 % (bootstrap; Newcombe for unpaired rates)
  double rel_change = 0.0;         // diff / |base_mean|; +-inf when base_mean = 0 != diff
  double p_value = 1.0;
  Verdict verdict = Verdict::NotComparable;
  std::string note;  // why not comparable, or what was dropped
};

// Pairs by seed when at least half of the smaller side's values have a partner (then only the
// pairs are used); otherwise compares the two samples as independent.
MetricComparison compareMetric(const MetricTraits& traits, const std::vector<SeededValue>& base,
                               const std::vector<SeededValue>& candidate,
                               const CompareSettings& settings);

// The verdict for a measured change: significant (p < alpha) and |rel_change| above the band;
// direction from the metric's Better.
Verdict verdictFor(const MetricTraits& traits, double diff, double rel_change, double p_value,
                   const CompareSettings& settings);

}  // namespace ab
