// The lidar's range limit: a limited sweep reads the full sweep's returns within the limit and
// +inf beyond (its range_max_m says the limit), and the full sweeps' noise does not depend on
// how many limited sweeps came between them (those draw from their own stream).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "sim/world/lidar_model.hpp"
#include "sim/world/ray_caster.hpp"
#include "sim/world/static_geometry.hpp"
#include "tests/support/store_fixture.hpp"

namespace ab {
namespace {

constexpr double kLimit_m = 1.5;

// Poses in the store's aisles, near shelves and far from them.
std::vector<Pose2> poses() {
  std::vector<Pose2> p;
  for (int i = 0; i < 24; ++i) p.push_back({-12.0 + 1.0 * i, -1.0 + 0.35 * (i % 7), 0.4 * i});
  return p;
}

TEST(SimLidarRangeLimit, ALimitedSweepReadsTheNearReturnsOnly) {
  b2World world(b2Vec2(0.0f, 0.0f));
  addStaticGeometry(world, referenceStoreGeometry());
  StaticRayCaster caster(world);
  LidarParams params;
  LidarModel full(params, false, 3), limited(params, false, 3);
  limited.setRangeLimit(kLimit_m);
  EXPECT_EQ(limited.rangeLimit_m(), kLimit_m);
  int near = 0, cut = 0;
  double t_s = 0.0;
  for (const Pose2& pose : poses()) {
    const std::vector<double> f = full.sweep(t_s, pose, caster).ranges_m;
    const LidarScan& l = limited.sweep(t_s, pose, caster);
    EXPECT_EQ(l.range_max_m, kLimit_m);
    ASSERT_EQ(l.ranges_m.size(), f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (f[i] < kLimit_m - 1e-5) {
        ++near;
        EXPECT_NEAR(l.ranges_m[i], f[i], 1e-5) << "ray " << i;  // float end points differ
      } else if (f[i] > kLimit_m + 1e-5) {
        cut += std::isfinite(f[i]) ? 1 : 0;
        EXPECT_TRUE(std::isinf(l.ranges_m[i])) << "ray " << i;
      }
    }
    t_s += 0.1;
  }
  EXPECT_GT(near, 500);
  EXPECT_GT(cut, 3000);
  // The full range again, and limits at or beyond it mean the full range too.
  limited.setRangeLimit(0.0);
  EXPECT_EQ(limited.sweep(t_s, poses()[0], caster).range_max_m, params.range_max_m);
  limited.setRangeLimit(params.range_max_m + 1.0);
  EXPECT_EQ(limited.rangeLimit_m(), 0.0);
  EXPECT_THROW(limited.setRangeLimit(-1.0), std::invalid_argument);
}

TEST(SimLidarRangeLimit, LimitedSweepsLeaveTheFullSweepsNoiseAlone) {
  b2World world(b2Vec2(0.0f, 0.0f));
  addStaticGeometry(world, referenceStoreGeometry());
  StaticRayCaster caster(world);
  LidarParams params;
  ASSERT_GT(params.noise_std_m, 0.0);
  // One lidar sweeps in full at every pose; the other takes two limited sweeps between them.
  LidarModel alone(params, true, 42), mixed(params, true, 42);
  double t_s = 0.0;
  int compared = 0, differ = 0;
  for (const Pose2& pose : poses()) {
    const std::vector<double> a = alone.sweep(t_s, pose, caster).ranges_m;
    const std::vector<double> b = mixed.sweep(t_s, pose, caster).ranges_m;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::isinf(a[i])) {
        EXPECT_TRUE(std::isinf(b[i]));
      } else {
        EXPECT_EQ(a[i], b[i]) << "ray " << i;  // to the bit: the same draws
        ++compared;
      }
    }
    mixed.setRangeLimit(kLimit_m);
    const LidarScan& l1 = mixed.sweep(t_s + 0.1, pose, caster);
    const std::vector<double> first = l1.ranges_m;
    const LidarScan& l2 = mixed.sweep(t_s + 0.2, pose, caster);
    // The limited sweeps are noisy too: two of them at one pose differ.
    for (std::size_t i = 0; i < first.size(); ++i)
      differ += std::isfinite(first[i]) && first[i] != l2.ranges_m[i] ? 1 : 0;
    mixed.setRangeLimit(0.0);
    t_s += 0.3;
  }
  EXPECT_GT(compared, 6000);
  EXPECT_GT(differ, 200);
}

}  // namespace
}  // namespace ab
