// Tests for robot/rng: fixed outputs (so a change of generator is noticed), stream independence,
// distribution moments.
#include <gtest/gtest.h>

#include <cmath>

#include "robot/rng/rng.hpp"

namespace ab {
namespace {

TEST(Rng, SplitmixMatchesReferenceValue) {
  // splitmix64 with state 0 returns 0xE220A8397B1DCDAF as its first output (Vigna's reference).
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFull);
}

TEST(Rng, SameSeedSameSequenceDifferentStreamsDiffer) {
  Rng a(42, Stream::Encoders), b(42, Stream::Encoders), c(42, Stream::Compass);
  int same_ac = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto va = a.next();
    EXPECT_EQ(va, b.next());
    same_ac += va == c.next();
  }
  EXPECT_EQ(same_ac, 0);
}

TEST(Rng, EpisodeSeedsDependOnEveryInput) {
  const auto s = deriveEpisodeSeed(1, 0, 0);
  EXPECT_NE(s, deriveEpisodeSeed(2, 0, 0));
  EXPECT_NE(s, deriveEpisodeSeed(1, 1, 0));
  EXPECT_NE(s, deriveEpisodeSeed(1, 0, 1));
  EXPECT_NE(deriveEpisodeSeed(1, 1, 0), deriveEpisodeSeed(1, 0, 1));
}

TEST(Rng, NormalHasUnitMomentsAndBelowIsInRange) {
  Rng r(7);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
  int counts[5] = {};
  for (int i = 0; i < 50000; ++i) {
    const auto k = r.below(5);
    ASSERT_LT(k, 5u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

}  // namespace
}  // namespace ab
