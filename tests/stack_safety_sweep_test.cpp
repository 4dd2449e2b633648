// The safety layer's geometry over many returns: the free travel of a set of points is exactly
// (to the bit) the least of its points' own, whatever the bounds that skip points on the way;
// the return memory keeps one return per cell (the newest sweep's, the first ray's within a
// sweep), only returns within its keep range and sector, and forgets them after memory_s.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "robot/rng/rng.hpp"
#include "robot/stack/safety_sweep.hpp"

namespace ab {
namespace {

constexpr double kRadius = 0.272;

double leastOfEach(const std::vector<Point2d>& points, double direction, double kappa) {
  double best = std::numeric_limits<double>::infinity();
  for (const Point2d& p : points) best = std::min(best, freeTravel_m(p, kRadius, direction, kappa));
  return best;
}

TEST(SafetySweep, ASetsTravelIsTheLeastOfItsPoints) {
  Rng rng(5);
  // Straight, gentle, tight and spot-turn arcs either way, and the straight threshold's edge.
  const std::vector<double> curvatures = {0.0, 1e-7, -1e-7, 1e-6, -2e-6, 1e-3,  -0.05,
                                          0.3, -1.0, 2.5,   -4.0, 9.0,   -30.0, 200.0};
  int finite = 0, zero = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double kappa = curvatures[static_cast<std::size_t>(trial) % curvatures.size()];
    const double direction = trial % 3 == 0 ? -1.0 : 1.0;
    std::vector<Point2d> points;
    for (int i = 0; i < 60; ++i) {
      const double a = rng.uniform(-std::numbers::pi, std::numbers::pi);
      // Points on and near the rim of the footprint and of the arc's track, where the
      // bounds are tightest; the rest anywhere in the memory's range.
      double d = rng.uniform(kRadius, 1.3);
      const bool rims = trial % 4 == 0;  // else only points clear of the footprint
      if (rims && i % 8 == 0) d = kRadius * (1.0 + rng.uniform(-1e-9, 1e-9));
      if (rims && i % 8 == 4) d = rng.uniform(0.05, kRadius);  // inside the footprint
      Point2d p{d * std::cos(a), d * std::sin(a)};
      if (i % 4 == 1 && std::abs(kappa) > 1e-3) {
        const double rho = 1.0 / std::abs(kappa);
        const double edge_m = rho + (i % 8 == 1 ? kRadius : -kRadius) + rng.uniform(-1e-7, 1e-7);
        const double b = rng.uniform(-std::numbers::pi, std::numbers::pi);
        p = {edge_m * std::cos(b), 1.0 / kappa + edge_m * std::sin(b)};
      }
      points.push_back(p);
    }
    // Fewer points too, so that sets with no blocking point (and with one) are common.
    const std::size_t n = 1 + static_cast<std::size_t>(trial) % points.size();
    points.resize(n);
    const double expect = leastOfEach(points, direction, kappa);
    const double got = freeTravel_m(points, kRadius, direction, kappa);
    if (std::isnan(expect)) {
      EXPECT_TRUE(std::isnan(got));
    } else {
      EXPECT_EQ(got, expect) << "trial " << trial << " k " << kappa << " n " << n;
    }
    finite += std::isfinite(expect) && expect > 0.0 ? 1 : 0;
    zero += expect == 0.0 ? 1 : 0;
  }
  EXPECT_GT(finite, 100);
  EXPECT_GT(zero, 20);
}

// A sweep from the base origin with returns only on the given rays.
LidarScan sweepWith(double t_s, const std::vector<std::pair<int, double>>& returns) {
  LidarScan s;
  s.t_s = t_s;
  s.angle_min_rad = -0.5 * std::numbers::pi;
  s.angle_increment_rad = std::numbers::pi / 180.0;
  s.ranges_m.assign(181, std::numeric_limits<double>::infinity());
  for (const auto& [ray, range_m] : returns) s.ranges_m[static_cast<std::size_t>(ray)] = range_m;
  return s;
}

TEST(SafetySweep, TheMemoryKeepsOneReturnPerCellNewestFirst) {
  ReturnMemory memory(3.0, 1.2, 0.1);
  // Ray 90 looks straight ahead. 0.52 m and 0.55 m lie in the same 10 cm cell (the first ray's
  // wins within one sweep); 1.5 m is beyond the keep range.
  memory.add(sweepWith(0.0, {{90, 0.55}, {91, 0.551}, {90 + 45, 0.5}, {10, 1.5}}), {},
             std::numbers::pi);
  std::vector<Point2d> kept;
  memory.inBaseFrame({}, &kept);
  ASSERT_EQ(memory.size(), 2u);
  // A later sweep's return in the first one's cell replaces it.
  memory.add(sweepWith(1.0, {{90, 0.52}}), {}, std::numbers::pi);
  memory.inBaseFrame({}, &kept);
  ASSERT_EQ(kept.size(), 2u);
  int ahead = 0;
  for (const Point2d& p : kept) {
    if (std::abs(p.y_m) < 1e-9) {
      ++ahead;
      EXPECT_NEAR(p.x_m, 0.52, 1e-12);
    }
  }
  EXPECT_EQ(ahead, 1);
  // Seen from 0.1 m further on (in the odometry frame) the returns sit 0.1 m nearer.
  memory.inBaseFrame({0.1, 0.0, 0.0}, &kept);
  for (const Point2d& p : kept) {
    if (std::abs(p.y_m) < 1e-9) {
      EXPECT_NEAR(p.x_m, 0.42, 1e-12);
    }
  }
  // After memory_s without them they are forgotten; the newest sweep's stay.
  memory.add(sweepWith(3.5, {{0, 0.4}}), {}, std::numbers::pi);
  EXPECT_EQ(memory.size(), 2u);  // the 1.0 s return and the new one
  memory.add(sweepWith(4.5, {}), {}, std::numbers::pi);
  EXPECT_EQ(memory.size(), 1u);
  // A return whose bearing lies outside the sector is not kept: ray 0 is 90 degrees right.
  ReturnMemory narrow(3.0, 1.2, 0.1);
  narrow.add(sweepWith(0.0, {{0, 0.4}, {90, 0.4}, {150, 0.4}}), {}, 0.5 * std::numbers::pi - 0.01);
  EXPECT_EQ(narrow.size(), 2u);
  // Returns beyond the keep range of the base where the sweep was taken are dropped later.
  memory.add(sweepWith(5.0, {}), {2.0, 0.0, 0.0}, std::numbers::pi);
  EXPECT_EQ(memory.size(), 0u);
}

}  // namespace
}  // namespace ab
