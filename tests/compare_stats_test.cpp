// The comparison statistics against textbook and hand-counted values: Wilcoxon and Mann–Whitney
// exact tables, normal approximations, McNemar's exact binomial, Fisher's tea tasting, Wilson
// and Newcombe intervals (Newcombe 1998), and the bootstrap's determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/compare/bootstrap.hpp"
#include "analysis/compare/count_tests.hpp"
#include "analysis/compare/rank_tests.hpp"
#include "robot/rng/rng.hpp"

namespace ab {
namespace {

TEST(CompareStats, MidRanksShareTies) {
  const std::vector<double> v = {3.0, 1.0, 3.0, 2.0};
  EXPECT_EQ(doubledMidRanks(v), (std::vector<long>{7, 2, 7, 4}));  // 3.5, 1, 3.5, 2
}

TEST(CompareStats, WilcoxonDarwinExact) {
  // Darwin's cross- vs self-fertilised plant height differences (Fisher 1935), as in the SciPy
  // documentation: W- = 24, W+ = 96, exact two-sided p = 169/4096.
  const std::vector<double> d = {6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75};
  const RankTestResult r = wilcoxonSignedRank(d);
  EXPECT_TRUE(r.exact);
  EXPECT_EQ(r.n, 15u);
  EXPECT_DOUBLE_EQ(r.statistic, 96.0);
  EXPECT_DOUBLE_EQ(r.p_value, 169.0 / 4096.0);
}

TEST(CompareStats, WilcoxonTableCriticalValueN10) {
  // Tables give T = 8 as the two-sided 5 % critical value for n = 10: 25 of the 1024 sign
  // patterns have T <= 8 (p = 0.0488), 33 have T <= 9 (p = 0.0645).
  std::vector<double> d = {1, 2, 3, 4, 5, 6, 7, -8, 9, 10};
  EXPECT_DOUBLE_EQ(wilcoxonSignedRank(d).p_value, 50.0 / 1024.0);
  d = {1, 2, 3, 4, 5, 6, 7, 8, -9, 10};
  EXPECT_DOUBLE_EQ(wilcoxonSignedRank(d).p_value, 66.0 / 1024.0);
  // Zeros are dropped: the same test with three zeros added.
  d.insert(d.end(), {0.0, 0.0, 0.0});
  EXPECT_EQ(wilcoxonSignedRank(d).n, 10u);
  EXPECT_DOUBLE_EQ(wilcoxonSignedRank(d).p_value, 66.0 / 1024.0);
}

TEST(CompareStats, WilcoxonNormalApproximation) {
  // n = 60 > exact limit, differences 1..60 with 1..20 negative: W+ = 1620, mean 915,
  // variance 60*61*121/24; z = (705 - 0.5)/sqrt(18452.5) = 5.18625, p = erfc(z/sqrt 2).
  std::vector<double> d;
  for (int i = 1; i <= 60; ++i) d.push_back(i <= 20 ? -i : i);
  const RankTestResult r = wilcoxonSignedRank(d);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 1620.0);
  EXPECT_NEAR(r.p_value, 2.1457151868636098e-07, 1e-15);
}

TEST(CompareStats, WilcoxonAllZeroIsNoEvidence) {
  const std::vector<double> d(8, 0.0);
  EXPECT_EQ(wilcoxonSignedRank(d).p_value, 1.0);
}

TEST(CompareStats, MannWhitneyExactTableN5) {
  // n1 = n2 = 5: 252 rank subsets; U = 0 in 1, U <= 2 in 4 (the table's 5 % critical value 2).
  std::vector<double> a = {1, 2, 3, 4, 5}, b = {6, 7, 8, 9, 10};
  RankTestResult r = mannWhitneyU(a, b);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 0.0);
  EXPECT_NEAR(r.p_value, 2.0 / 252.0, 1e-15);
  a = {1, 2, 3, 4, 7};
  b = {5, 6, 8, 9, 10};
  r = mannWhitneyU(a, b);
  EXPECT_DOUBLE_EQ(r.statistic, 2.0);
  EXPECT_NEAR(r.p_value, 8.0 / 252.0, 1e-15);
  // Symmetric: swapping the samples gives U' = n1 n2 - U and the same p.
  const RankTestResult s = mannWhitneyU(b, a);
  EXPECT_DOUBLE_EQ(s.statistic, 23.0);
  EXPECT_NEAR(s.p_value, r.p_value, 1e-15);
}

TEST(CompareStats, MannWhitneyNormalApproximation) {
  // 30 vs 30 completely separated: U = 0, mean 450, variance 900*61/12; z = 449.5/67.64.
  std::vector<double> a, b;
  for (int i = 1; i <= 30; ++i) a.push_back(i), b.push_back(30 + i);
  const RankTestResult r = mannWhitneyU(a, b);
  EXPECT_FALSE(r.exact);
  EXPECT_NEAR(r.p_value, 3.019859359162151e-11, 1e-18);
}

TEST(CompareStats, McNemarExactBinomial) {
  EXPECT_DOUBLE_EQ(mcnemarExact(1, 9), 22.0 / 1024.0);  // 2 (1 + 10) / 2^10
  EXPECT_DOUBLE_EQ(mcnemarExact(0, 5), 2.0 / 32.0);     // five flips all one way: not < 0.05
  EXPECT_DOUBLE_EQ(mcnemarExact(6, 0), 2.0 / 64.0);     // six: significant
  EXPECT_EQ(mcnemarExact(4, 4), 1.0);
  EXPECT_EQ(mcnemarExact(0, 0), 1.0);
}

TEST(CompareStats, FisherExact) {
  // Fisher's lady tasting tea, 3 of 4 right: two-sided p = 34/70.
  EXPECT_NEAR(fisherExact(3, 1, 1, 3), 34.0 / 70.0, 1e-12);
  // Men/women dieting example (1, 9; 11, 3): p = 0.002759456 (hypergeometric sum by hand).
  EXPECT_NEAR(fisherExact(1, 9, 11, 3), 0.002759456185220083, 1e-12);
  EXPECT_NEAR(fisherExact(5, 5, 5, 5), 1.0, 1e-12);
}

TEST(CompareStats, WilsonIntervalNewcombeExamples) {
  // Newcombe (1998), Statistics in Medicine 17:857, Table II, method 3 (score).
  struct Case {
    std::size_t k, n;
    double lo, hi;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const Interval w = wilsonInterval(c.k, c.n);
    EXPECT_NEAR(w.lo, c.lo, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(w.hi, c.hi, 5e-5) << c.k << "/" << c.n;
  }
  // 0 of n: the upper end is z^2 / (n + z^2).
  EXPECT_NEAR(wilsonInterval(0, 10).hi, kZ95 * kZ95 / (10 + kZ95 * kZ95), 1e-15);
}

TEST(CompareStats, NewcombeDifferenceExample) {
  // Newcombe (1998b), Statistics in Medicine 17:873, example (a): 56/70 - 48/80, method 10:
  // 0.0524 to 0.3339.
  const Interval d = newcombeDifference(48, 80, 56, 70);
  EXPECT_NEAR(d.lo, 0.0524, 5e-5);
  EXPECT_NEAR(d.hi, 0.3339, 5e-5);
}

TEST(CompareStats, BootstrapIsDeterministicAndCoversTheMean) {
  Rng rng(7);
  std::vector<double> d(50);
  for (double& x : d) x = rng.normal(0.3, 1.0);
  const Interval a = pairedBootstrapMeanCi(d), b = pairedBootstrapMeanCi(d);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  double mean = 0.0;
  for (double x : d) mean += x / 50.0;
  EXPECT_LT(a.lo, mean);
  EXPECT_GT(a.hi, mean);
  // Width close to the normal theory's 2 * 1.96 * s / sqrt(n) (about 0.55 for s = 1, n = 50).
  double ss = 0.0;
  for (double x : d) ss += (x - mean) * (x - mean);
  const double expected = 2.0 * 1.96 * std::sqrt(ss / 49.0) / std::sqrt(50.0);
  EXPECT_NEAR(a.hi - a.lo, expected, 0.15 * expected);
  // A constant shift has no spread: the interval is the shift itself.
  const std::vector<double> constant(20, 0.25);
  EXPECT_EQ(pairedBootstrapMeanCi(constant).lo, 0.25);
  EXPECT_EQ(pairedBootstrapMeanCi(constant).hi, 0.25);
  const std::vector<double> x = {1, 2, 3}, y = {11, 12, 13};
  const Interval u = unpairedBootstrapMeanDiffCi(x, y);
  EXPECT_GE(u.lo, 10.0 - 2.0);
  EXPECT_LE(u.hi, 10.0 + 2.0);
  EXPECT_LE(u.lo, 10.0);
  EXPECT_GE(u.hi, 10.0);
}

}  // namespace
}  // namespace ab
