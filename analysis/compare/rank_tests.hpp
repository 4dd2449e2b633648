// Rank tests on continuous metrics: the Wilcoxon signed-rank test for paired differences and
// the Mann–Whitney U test for two independent samples, both two-sided.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace ab {

struct RankTestResult {
  double statistic = 0.0;  // Wilcoxon: W+ (sum of ranks of positive differences); M–W: U of a
  double p_value = 1.0;    // two-sided
  bool exact = false;      // exact (permutation) distribution rather than the normal one
  std::size_t n = 0;       // Wilcoxon: non-zero differences used; M–W: n_a + n_b
};

// Up to this many non-zero differences (Wilcoxon) or pooled values (M–W), p comes from the exact
// permutation distribution, conditional on the tie pattern (a counting recursion over ranks);
// above it, from the normal approximation with tie and continuity corrections.
inline constexpr std::size_t kExactRankTestMaxN = 50;

// Mid-ranks, 1-based, doubled so they are integers: tied values share (first + last) of their
// positions in sorted order. Returned in input order.
std::vector<long> doubledMidRanks(std::span<const double> values);

// Wilcoxon signed-rank on paired differences (candidate - base). Zero differences are dropped
// (Wilcoxon's own convention); with none left, p = 1.
RankTestResult wilcoxonSignedRank(std::span<const double> differences);

// Mann–Whitney U test of a against b; U counts pairs (a_i > b_j) plus half the ties.
RankTestResult mannWhitneyU(std::span<const double> a, std::span<const double> b);

}  // namespace ab
