// Percentile bootstrap confidence intervals of a mean difference, paired (resampling the
// per-seed differences) or unpaired (resampling each sample on its own). Deterministic: a fixed
// number of resamples drawn from an ab::Rng with a fixed seed, so the same data give the same
// interval to the bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "analysis/compare/count_tests.hpp"

namespace ab {

struct BootstrapSettings {
  std::size_t resamples = 10000;
  std::uint64_t seed = 0x5eed'b007'57a9ull;  // fixed: the interval is a function of the data
  double level = 0.95;
};

// Interval of mean(differences) (the paired design: one difference per seed). Empty input gives
// [0, 0].
Interval pairedBootstrapMeanCi(std::span<const double> differences,
                               const BootstrapSettings& settings = {});

// Interval of mean(b) - mean(a) for independent samples. Either empty gives [0, 0].
Interval unpairedBootstrapMeanDiffCi(std::span<const double> a, std::span<const double> b,
                                     const BootstrapSettings& settings = {});

}  // namespace ab
