// Exact tests and score intervals for rates; see count_tests.hpp. Probabilities go through
// log-factorials (lgamma) so large tables neither overflow nor lose the small tails.
#include "analysis/compare/count_tests.hpp"

#include <algorithm>
#include <cmath>

namespace ab {
namespace {

double logChoose(double n, double k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

}  // namespace

double mcnemarExact(std::size_t b, std::size_t c) {
  const std::size_t n = b + c;
  if (n == 0) return 1.0;
  const std::size_t k = std::min(b, c);
  double tail = 0.0;
  if (n <= 1000) {
    // C(n, i) / 2^n by the exact-as-possible recursion term_{i+1} = term_i (n - i) / (i + 1),
    // so small tables give the exact binomial fractions.
    double term = std::ldexp(1.0, -static_cast<int>(n));
    for (std::size_t i = 0; i <= k; ++i) {
      tail += term;
      term = term * static_cast<double>(n - i) / static_cast<double>(i + 1);
    }
  } else {
    for (std::size_t i = 0; i <= k; ++i)
      tail += std::exp(logChoose(static_cast<double>(n), static_cast<double>(i)) -
                       static_cast<double>(n) * std::log(2.0));
  }
  return std::min(1.0, 2.0 * tail);
}

double fisherExact(std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
  const double row1 = static_cast<double>(a + b), row2 = static_cast<double>(c + d);
  const double col1 = static_cast<double>(a + c), n = row1 + row2;
  // log P(top-left cell = x) for the fixed margins.
  auto logP = [&](double x) {
    return logChoose(row1, x) + logChoose(row2, col1 - x) - logChoose(n, col1);
  };
  const double observed = logP(static_cast<double>(a));
  const std::size_t lo = (a + c > c + d) ? a + c - (c + d) : 0;
  const std::size_t hi = std::min(a + b, a + c);
  double p = 0.0;
  for (std::size_t x = lo; x <= hi; ++x) {
    const double lp = logP(static_cast<double>(x));
    if (lp <= observed + std::log1p(1e-7)) p += std::exp(lp);
  }
  return std::min(1.0, p);
}

Interval wilsonInterval(std::size_t k, std::size_t n, double z) {
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Interval newcombeDifference(std::size_t k1, std::size_t n1, std::size_t k2, std::size_t n2,
                            double z) {
  const double p1 = static_cast<double>(k1) / static_cast<double>(n1);
  const double p2 = static_cast<double>(k2) / static_cast<double>(n2);
  const Interval w1 = wilsonInterval(k1, n1, z), w2 = wilsonInterval(k2, n2, z);
  const double d = p2 - p1;
  return {d - std::hypot(p2 - w2.lo, w1.hi - p1), d + std::hypot(w2.hi - p2, p1 - w1.lo)};
}

}  // namespace ab
