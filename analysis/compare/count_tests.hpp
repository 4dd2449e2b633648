// Tests and intervals for rates (k successes of n): McNemar's exact test for paired outcomes,
// Fisher's exact test for two independent samples, Wilson's score interval and Newcombe's
// interval for a difference of two independent rates.
#pragma once

#include <cstddef>

namespace ab {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// z for a two-sided 95 % interval.
inline constexpr double kZ95 = 1.959963984540054;

// Exact McNemar test: of the discordant pairs, b went 1 -> 0 and c went 0 -> 1; under the null
// each discordant pair is a fair coin, so p = min(1, 2 P(Bin(b + c, 1/2) <= min(b, c))). No
// discordant pairs gives p = 1.
double mcnemarExact(std::size_t b, std::size_t c);

// Fisher's exact test on the 2x2 table [[a, b], [c, d]] (rows: samples, columns: success,
// failure). Two-sided: sums the hypergeometric probabilities of all tables with the same margins
// that are no more likely than the observed one (relative tolerance 1e-7, as R's fisher.test).
double fisherExact(std::size_t a, std::size_t b, std::size_t c, std::size_t d);

// Wilson score interval for k of n (n > 0), at normal quantile z.
Interval wilsonInterval(std::size_t k, std::size_t n, double z = kZ95);

// Newcombe's hybrid score interval (his method 10) for p2 - p1, rates k1/n1 and k2/n2.
Interval newcombeDifference(std::size_t k1, std::size_t n1, std::size_t k2, std::size_t n2,
                            double z = kZ95);

}  // namespace ab
