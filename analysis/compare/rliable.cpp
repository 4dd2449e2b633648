// rliable's summaries with a seed-paired stratified bootstrap; see rliable.hpp.
#include "analysis/compare/rliable.hpp"

#include <algorithm>
#include <cmath>

#include "robot/rng/rng.hpp"

namespace ab {
namespace {

std::vector<double> pooled(const std::vector<PairedStratum>& strata, bool candidate) {
  std::vector<double> all;
  for (const PairedStratum& s : strata) {
    const std::vector<double>& v = candidate ? s.candidate : s.base;
    all.insert(all.end(), v.begin(), v.end());
  }
  return all;
}

// Percentile interval of bootstrap replicates, read as bootstrap.cpp does.
Interval percentiles(std::vector<double> values, double level) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  const double last = static_cast<double>(values.size() - 1);
  auto at = [&](double q) { return values[static_cast<std::size_t>(std::lround(q * last))]; };
  return {at((1.0 - level) / 2.0), at((1.0 + level) / 2.0)};
}

// One seed-paired stratified resample: within each stratum, as many pairs as it has, drawn
// with replacement; a drawn pair brings both runs' values.
std::vector<PairedStratum> resample(const std::vector<PairedStratum>& strata, Rng& rng) {
  std::vector<PairedStratum> out(strata.size());
  for (std::size_t s = 0; s < strata.size(); ++s) {
    const std::size_t n = strata[s].base.size();
    out[s].base.resize(n);
    out[s].candidate.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = rng.below(n);
      out[s].base[i] = strata[s].base[k];
      out[s].candidate[i] = strata[s].candidate[k];
    }
  }
  return out;
}

}  // namespace

double interquartileMean(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t cut = values.size() / 4;
  double sum = 0.0;
  for (std::size_t i = cut; i < values.size() - cut; ++i) sum += values[i];
  return sum / static_cast<double>(values.size() - 2 * cut);
}

double fractionAtLeast(const std::vector<double>& values, double threshold) {
  if (values.empty()) return 0.0;
  const auto n =
      std::count_if(values.begin(), values.end(), [&](double v) { return v >= threshold; });
  return static_cast<double>(n) / static_cast<double>(values.size());
}

double pairedProbabilityOfImprovement(const std::vector<PairedStratum>& strata) {
  double sum = 0.0;
  int counted = 0;
  for (const PairedStratum& s : strata) {
    if (s.base.empty()) continue;
    double wins = 0.0;
    for (std::size_t i = 0; i < s.base.size(); ++i)
      wins += s.candidate[i] > s.base[i] ? 1.0 : (s.candidate[i] == s.base[i] ? 0.5 : 0.0);
    sum += wins / static_cast<double>(s.base.size());
    ++counted;
  }
  return counted == 0 ? 0.5 : sum / counted;
}

RliableSummary rliableSummary(const std::string& metric, const std::vector<PairedStratum>& strata,
                              const BootstrapSettings& settings) {
  RliableSummary out;
  out.metric = metric;
  for (const PairedStratum& s : strata)
    if (!s.base.empty()) {
      ++out.strata;
      out.pairs += s.base.size();
    }
  const std::vector<double> base = pooled(strata, false), candidate = pooled(strata, true);
  out.base_iqm = interquartileMean(base);
  out.candidate_iqm = interquartileMean(candidate);
  out.iqm_diff = out.candidate_iqm - out.base_iqm;
  out.p_improvement = pairedProbabilityOfImprovement(strata);
  double top = 0.0;
  for (const std::vector<double>* v : {&base, &candidate})
    for (double x : *v)
      if (std::isfinite(x)) top = std::max(top, x);
  for (int k = 0; k <= static_cast<int>(std::ceil(top)); ++k) out.thresholds.push_back(k);
  for (double k : out.thresholds) {
    out.base_profile.push_back(fractionAtLeast(base, k));
    out.candidate_profile.push_back(fractionAtLeast(candidate, k));
  }
  if (out.pairs == 0 || settings.resamples == 0) {
    out.base_profile_ci.resize(out.thresholds.size());
    out.candidate_profile_ci.resize(out.thresholds.size());
    return out;
  }

  const std::size_t n_k = out.thresholds.size();
  std::vector<double> base_iqm, candidate_iqm, diff, poi;
  std::vector<std::vector<double>> base_prof(n_k), candidate_prof(n_k);
  Rng rng(settings.seed);
  for (std::size_t r = 0; r < settings.resamples; ++r) {
    const std::vector<PairedStratum> draw = resample(strata, rng);
    const std::vector<double> b = pooled(draw, false), c = pooled(draw, true);
    base_iqm.push_back(interquartileMean(b));
    candidate_iqm.push_back(interquartileMean(c));
    diff.push_back(candidate_iqm.back() - base_iqm.back());
    poi.push_back(pairedProbabilityOfImprovement(draw));
    for (std::size_t k = 0; k < n_k; ++k) {
      base_prof[k].push_back(fractionAtLeast(b, out.thresholds[k]));
      candidate_prof[k].push_back(fractionAtLeast(c, out.thresholds[k]));
    }
  }
  out.base_iqm_ci = percentiles(base_iqm, settings.level);
  out.candidate_iqm_ci = percentiles(candidate_iqm, settings.level);
  out.iqm_diff_ci = percentiles(diff, settings.level);
  out.p_improvement_ci = percentiles(poi, settings.level);
  for (std::size_t k = 0; k < n_k; ++k) {
    out.base_profile_ci.push_back(percentiles(base_prof[k], settings.level));
    out.candidate_profile_ci.push_back(percentiles(candidate_prof[k], settings.level));
  }
  return out;
}

}  // namespace ab
