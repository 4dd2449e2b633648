// One metric, one configuration, base vs candidate; see metric_compare.hpp.
#include "analysis/compare/metric_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "analysis/compare/rank_tests.hpp"
#include "analysis/compare/run_table.hpp"
#include "robot/api/input_error.hpp"

namespace ab {
namespace {

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::size_t ones(const std::vector<double>& v) {
  return static_cast<std::size_t>(
      std::count_if(v.begin(), v.end(), [](double x) { return x != 0.0; }));
}

std::vector<double> finiteValues(const std::vector<SeededValue>& values) {
  std::vector<double> out;
  for (const SeededValue& v : values)
    if (!std::isnan(v.value)) out.push_back(v.value);
  return out;
}

double relativeChange(double diff, double base_mean) {
  if (diff == 0.0) return 0.0;
  if (base_mean == 0.0)
    return diff > 0.0 ? std::numeric_limits<double>::infinity()
                      : -std::numeric_limits<double>::infinity();
  return diff / std::abs(base_mean);
}

void comparePaired(MetricComparison& c, const std::vector<double>& base,
                   const std::vector<double>& candidate, const CompareSettings& settings) {
  std::vector<double> diffs(base.size());
  for (std::size_t i = 0; i < base.size(); ++i) diffs[i] = candidate[i] - base[i];
  c.diff_ci = pairedBootstrapMeanCi(diffs, settings.bootstrap);
  if (c.traits.binary) {
    std::size_t b = 0, k = 0;  // b: 1 -> 0, k: 0 -> 1
    for (std::size_t i = 0; i < base.size(); ++i) {
      if (base[i] != 0.0 && candidate[i] == 0.0) ++b;
      if (base[i] == 0.0 && candidate[i] != 0.0) ++k;
    }
    c.test = TestKind::McNemar;
    c.p_value = mcnemarExact(b, k);
  } else {
    c.test = TestKind::Wilcoxon;
    c.p_value = wilcoxonSignedRank(diffs).p_value;
  }
}

void compareUnpaired(MetricComparison& c, const std::vector<double>& base,
                     const std::vector<double>& candidate, const CompareSettings& settings) {
  if (c.traits.binary) {
    const std::size_t kb = ones(base), kc = ones(candidate);
    c.test = TestKind::Fisher;
    c.p_value = fisherExact(kb, base.size() - kb, kc, candidate.size() - kc);
    c.diff_ci = newcombeDifference(kb, base.size(), kc, candidate.size());
  } else {
    c.test = TestKind::MannWhitney;
    c.p_value = mannWhitneyU(candidate, base).p_value;
    c.diff_ci = unpairedBootstrapMeanDiffCi(base, candidate, settings.bootstrap);
  }
}

}  // namespace

std::string verdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::Better:
      return "better";
    case Verdict::Worse:
      return "worse";
    case Verdict::NoChange:
      return "no change";
    case Verdict::Changed:
      return "changed";
    case Verdict::NotComparable:
      return "not comparable";
  }
  return "not comparable";
}

std::string testName(TestKind test) {
  switch (test) {
    case TestKind::None:
      return "none";
    case TestKind::Wilcoxon:
      return "wilcoxon";
    case TestKind::MannWhitney:
      return "mann-whitney";
    case TestKind::McNemar:
      return "mcnemar";
    case TestKind::Fisher:
      return "fisher";
  }
  return "none";
}

void requireValidSettings(const CompareSettings& settings) {
  if (!(settings.alpha > 0.0 && settings.alpha < 1.0))
    throw InputError("--alpha", 0, "", "must be in (0, 1)");
  if (!(settings.band_pct >= 0.0)) throw InputError("--band", 0, "", "must not be negative");
}

MetricTraits metricTraits(const std::string& name) {
  MetricTraits traits;
  traits.name = name;
  if (name == kStatusOkMetric) {
    traits.unit = "rate";
    traits.better = Better::Higher;
    traits.decimals = 3;
    traits.binary = true;
    return traits;
  }
  const int i = metricIndex(name);
  if (i < 0) return traits;
  const MetricInfo& info = metricRegistry()[static_cast<std::size_t>(i)];
  traits.unit = info.unit;
  traits.better = info.better;
  traits.decimals = info.decimals;
  traits.binary = info.unit == "bool";
  return traits;
}

Verdict verdictFor(const MetricTraits& traits, double diff, double rel_change, double p_value,
                   const CompareSettings& settings) {
  const bool significant = p_value < settings.alpha;
  const bool practical = std::abs(rel_change) * 100.0 > settings.band_pct;
  if (!significant || !practical) return Verdict::NoChange;
  if (traits.better == Better::Neither) return Verdict::Changed;
  return (diff > 0.0) == (traits.better == Better::Higher) ? Verdict::Better : Verdict::Worse;
}

MetricComparison compareMetric(const MetricTraits& traits, const std::vector<SeededValue>& base,
                               const std::vector<SeededValue>& candidate,
                               const CompareSettings& settings) {
  MetricComparison c;
  c.traits = traits;
  std::vector<double> base_values = finiteValues(base), candidate_values = finiteValues(candidate);
  if (base_values.empty() || candidate_values.empty()) {
    c.n_base = base_values.size();
    c.n_candidate = candidate_values.size();
    c.note = base_values.empty() ? "no values in the base run" : "no values in the candidate run";
    return c;
  }
  // Seeds are unique within one configuration of a run; the map finds each base seed's partner.
  std::map<std::string, double> base_by_seed;
  for (const SeededValue& v : base)
    if (!std::isnan(v.value)) base_by_seed.emplace(v.seed, v.value);
  std::vector<double> paired_base, paired_candidate;
  for (const SeededValue& v : candidate) {
    const auto it = std::isnan(v.value) ? base_by_seed.end() : base_by_seed.find(v.seed);
    if (it == base_by_seed.end()) continue;
    paired_base.push_back(it->second);
    paired_candidate.push_back(v.value);
  }
  const std::size_t smaller = std::min(base_values.size(), candidate_values.size());
  c.paired = !paired_base.empty() && 2 * paired_base.size() >= smaller;
  if (c.paired) {
    if (paired_base.size() < std::max(base_values.size(), candidate_values.size()))
      c.note = "unmatched seeds dropped";
    base_values = std::move(paired_base);
    candidate_values = std::move(paired_candidate);
  }
  c.n_base = base_values.size();
  c.n_candidate = candidate_values.size();
  c.base_mean = mean(base_values);
  c.candidate_mean = mean(candidate_values);
  if (traits.binary) {
    c.base_ci = wilsonInterval(ones(base_values), base_values.size());
    c.candidate_ci = wilsonInterval(ones(candidate_values), candidate_values.size());
  } else {
    c.base_ci = {c.base_mean, c.base_mean};
    c.candidate_ci = {c.candidate_mean, c.candidate_mean};
  }
  c.diff = c.candidate_mean - c.base_mean;
  if (c.paired)
    comparePaired(c, base_values, candidate_values, settings);
  else
    compareUnpaired(c, base_values, candidate_values, settings);
  c.rel_change = relativeChange(c.diff, c.base_mean);
  c.verdict = verdictFor(traits, c.diff, c.rel_change, c.p_value, settings);
  return c;
}

}  // namespace ab
