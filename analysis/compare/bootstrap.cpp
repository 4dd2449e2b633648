// Bootstrap intervals; see bootstrap.hpp. Resample means are sorted and the interval read at the
// (1 - level)/2 and (1 + level)/2 order statistics.
#include "analysis/compare/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "robot/rng/rng.hpp"

namespace ab {
namespace {

double resampleMean(std::span<const double> values, Rng& rng) {
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) sum += values[rng.below(values.size())];
  return sum / static_cast<double>(values.size());
}

Interval percentiles(std::vector<double>& means, double level) {
  std::sort(means.begin(), means.end());
  const double last = static_cast<double>(means.size() - 1);
  auto at = [&](double q) { return means[static_cast<std::size_t>(std::lround(q * last))]; };
  return {at((1.0 - level) / 2.0), at((1.0 + level) / 2.0)};
}

}  // namespace

Interval pairedBootstrapMeanCi(std::span<const double> differences,
                               const BootstrapSettings& settings) {
  if (differences.empty() || settings.resamples == 0) return {};
  Rng rng(settings.seed);
  std::vector<double> means(settings.resamples);
  for (double& m : means) m = resampleMean(differences, rng);
  return percentiles(means, settings.level);
}

Interval unpairedBootstrapMeanDiffCi(std::span<const double> a, std::span<const double> b,
                                     const BootstrapSettings& settings) {
  if (a.empty() || b.empty() || settings.resamples == 0) return {};
  Rng rng(settings.seed);
  std::vector<double> diffs(settings.resamples);
  for (double& d : diffs) {
    const double mean_a = resampleMean(a, rng);
    d = resampleMean(b, rng) - mean_a;
  }
  return percentiles(diffs, settings.level);
}

}  // namespace ab
