// Signed-rank and rank-sum tests; see rank_tests.hpp. Exact p-values count rank assignments in
// doubles (every count stays below 2^53 for n <= 50, so they are exact integers).
#include "analysis/compare/rank_tests.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ab {
namespace {

// Two-sided p from the lower and upper tail probabilities of the observed statistic.
double twoSided(double lower, double upper) { return std::min(1.0, 2.0 * std::min(lower, upper)); }

// Normal approximation with continuity correction: |x - mean| shrunk by 0.5 (halved step of the
// doubled statistic is 1, of the statistic 0.5).
double normalTwoSided(double x, double mean, double variance) {
  if (variance <= 0.0) return 1.0;
  const double z = std::max(0.0, std::abs(x - mean) - 0.5) / std::sqrt(variance);
  return std::min(1.0, std::erfc(z / std::sqrt(2.0)));
}

// Sum over tie groups of t^3 - t, for the variance corrections.
double tieTerm(std::span<const double> sorted_values) {
  double sum = 0.0;
  for (std::size_t i = 0; i < sorted_values.size();) {
    std::size_t j = i;
    while (j < sorted_values.size() && sorted_values[j] == sorted_values[i]) ++j;
    const double t = static_cast<double>(j - i);
    sum += t * t * t - t;
    i = j;
  }
  return sum;
}

std::vector<double> sortedCopy(std::span<const double> values) {
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

std::vector<long> doubledMidRanks(std::span<const double> values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<long> ranks(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && values[order[j]] == values[order[i]]) ++j;
    // Positions i..j-1 (0-based) are ranks i+1..j; doubled mid-rank = (i+1) + j.
    const long doubled = static_cast<long>(i + 1 + j);
    for (std::size_t k = i; k < j; ++k) ranks[order[k]] = doubled;
    i = j;
  }
  return ranks;
}

RankTestResult wilcoxonSignedRank(std::span<const double> differences) {
  std::vector<double> magnitudes;
  std::vector<bool> positive;
  for (double d : differences)
    if (d != 0.0) {
      magnitudes.push_back(std::abs(d));
      positive.push_back(d > 0.0);
    }
  RankTestResult result;
  result.n = magnitudes.size();
  if (magnitudes.empty()) {
    result.exact = true;
    return result;
  }
  const std::vector<long> ranks = doubledMidRanks(magnitudes);
  long w2 = 0;  // doubled W+
  for (std::size_t i = 0; i < ranks.size(); ++i)
    if (positive[i]) w2 += ranks[i];
  result.statistic = 0.5 * static_cast<double>(w2);
  const double n = static_cast<double>(result.n);

  if (result.n <= kExactRankTestMaxN) {
    // count[s]: sign assignments whose doubled positive-rank sum is s.
    const long total = std::accumulate(ranks.begin(), ranks.end(), 0L);
    std::vector<double> count(static_cast<std::size_t>(total) + 1, 0.0);
    count[0] = 1.0;
    long reach = 0;
    for (long r : ranks) {
      for (long s = reach; s >= 0; --s) count[s + r] += count[s];
      reach += r;
    }
    double lower = 0.0, upper = 0.0;
    for (long s = 0; s <= total; ++s) {
      if (s <= w2) lower += count[s];
      if (s >= w2) upper += count[s];
    }
    const double all = std::ldexp(1.0, static_cast<int>(result.n));
    result.p_value = twoSided(lower / all, upper / all);
    result.exact = true;
    return result;
  }
  const double mean = n * (n + 1.0) / 4.0;
  const double variance =
      n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tieTerm(sortedCopy(magnitudes)) / 48.0;
  result.p_value = normalTwoSided(result.statistic, mean, variance);
  return result;
}

RankTestResult mannWhitneyU(std::span<const double> a, std::span<const double> b) {
  RankTestResult result;
  result.n = a.size() + b.size();
  if (a.empty() || b.empty()) return result;
  std::vector<double> pooled(a.begin(), a.end());
  pooled.insert(pooled.end(), b.begin(), b.end());
  const std::vector<long> ranks = doubledMidRanks(pooled);
  long r2 = 0;  // doubled rank sum of a
  for (std::size_t i = 0; i < a.size(); ++i) r2 += ranks[i];
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  result.statistic = 0.5 * static_cast<double>(r2) - na * (na + 1.0) / 2.0;

  if (result.n <= kExactRankTestMaxN) {
    // count[k][s]: subsets of k pooled values with doubled rank sum s.
    const std::size_t k_max = a.size();
    const long total = std::accumulate(ranks.begin(), ranks.end(), 0L);
    const std::size_t width = static_cast<std::size_t>(total) + 1;
    std::vector<double> count((k_max + 1) * width, 0.0);
    count[0] = 1.0;
    for (long r : ranks)
      for (std::size_t k = k_max; k >= 1; --k)
        for (long s = total - r; s >= 0; --s)
          count[k * width + static_cast<std::size_t>(s + r)] +=
              count[(k - 1) * width + static_cast<std::size_t>(s)];
    double lower = 0.0, upper = 0.0, all = 0.0;
    for (long s = 0; s <= total; ++s) {
      const double c = count[k_max * width + static_cast<std::size_t>(s)];
      all += c;
      if (s <= r2) lower += c;
      if (s >= r2) upper += c;
    }
    result.p_value = twoSided(lower / all, upper / all);
    result.exact = true;
    return result;
  }
  const double n = na + nb;
  const double variance =
      na * nb / 12.0 * ((n + 1.0) - tieTerm(sortedCopy(pooled)) / (n * (n - 1.0)));
  result.p_value = normalTwoSided(result.statistic, na * nb / 2.0, variance);
  return result;
}

}  // namespace ab
