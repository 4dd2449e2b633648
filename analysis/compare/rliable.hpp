// The aggregate summaries rliable recommends for few-run comparisons (Agarwal et al., "Deep RL
// at the Edge of the Statistical Precipice", NeurIPS 2021): the interquartile mean (IQM), the
// performance profile and the probability of improvement, with intervals from a stratified
// bootstrap. Here the two runs share their episode seeds, so the bootstrap resamples seed pairs
// within each configuration (the stratum) and applies the same draw to both runs, and the
// probability of improvement is the paired one: P(B > A) + 1/2 P(B = A) over matched seeds.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/compare/bootstrap.hpp"
#include "analysis/compare/count_tests.hpp"

namespace ab {

// One stratum (configuration): the metric's values of both runs, aligned by seed.
struct PairedStratum {
  std::string label;
  std::vector<double> base, candidate;  // same length; element i is seed i of the stratum
};

struct RliableSummary {
  std::string metric;
  std::size_t strata = 0, pairs = 0;
  double base_iqm = 0.0, candidate_iqm = 0.0, iqm_diff = 0.0;  // diff = candidate - base
  Interval base_iqm_ci, candidate_iqm_ci, iqm_diff_ci;
  // Performance profile: fraction of episodes whose value is >= thresholds[k].
  std::vector<double> thresholds;
  std::vector<double> base_profile, candidate_profile;
  std::vector<Interval> base_profile_ci, candidate_profile_ci;
  // Paired probability of improvement, the mean over strata of the per-stratum value.
  double p_improvement = 0.5;
  Interval p_improvement_ci;
};

// The mean of the middle half: scipy.stats.trim_mean(values, 0.25), which rliable uses (drops
// floor(n / 4) values from each end). Empty input gives 0.
double interquartileMean(std::vector<double> values);

// Fraction of values >= threshold (empty input gives 0).
double fractionAtLeast(const std::vector<double>& values, double threshold);

// Per stratum the fraction of pairs with candidate > base plus half the ties, averaged over the
// strata that have pairs (0.5 when none has).
double pairedProbabilityOfImprovement(const std::vector<PairedStratum>& strata);

// Every summary with percentile intervals from `settings.resamples` seed-paired stratified
// resamples (deterministic: the settings' fixed seed). Thresholds are the integers 0..ceil(max)
// of the values seen, so a count metric (blocks collected) gets k = 0..max.
RliableSummary rliableSummary(const std::string& metric, const std::vector<PairedStratum>& strata,
                              const BootstrapSettings& settings = {});

}  // namespace ab
