// The fast static ray caster against Box2D's own b2World::RayCast on thousands of random rays
// and full lidar fans in the reference project's store: ranges must agree within 1e-6 m.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "robot/rng/rng.hpp"
#include "sim/world/ray_caster.hpp"
#include "sim/world/static_geometry.hpp"
#include "tests/support/store_fixture.hpp"

namespace ab {
namespace {

// The store plus a few rotated boxes, so that the general (non axis-aligned) path is tested.
World testWorld() {
  World w = referenceStoreGeometry();
  for (int i = 0; i < 6; ++i) {
    BoxObstacle b;
    b.name = "crate" + std::to_string(i);
    b.center_m = {-11.0 + 1.3 * i, -6.0 + 0.4 * i};
    b.size_m = {0.6 + 0.1 * i, 0.4};
    b.yaw_rad = 0.3 + 0.5 * i;
    w.tables.push_back(b);
  }
  return w;
}

double range(float fraction, double length_m) {
  return fraction <= 1.0f ? fraction * length_m : INFINITY;
}

TEST(SimRayCaster, SingleRaysMatchBox2D) {
  b2World world(b2Vec2(0.0f, 0.0f));
  addStaticGeometry(world, testWorld());
  StaticRayCaster caster(world);
  ASSERT_EQ(caster.polygonCount(), 4 + 8 + 1 + 6);
  Rng rng(7);
  int hits = 0;
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double x = rng.uniform(-15.5, 15.0), y = rng.uniform(-8.5, 8.0);  // inside boxes too
    const double a = rng.uniform(-std::numbers::pi, std::numbers::pi), len = rng.uniform(0.05, 8.0);
    const b2Vec2 p1(static_cast<float>(x), static_cast<float>(y));
    const b2Vec2 p2(static_cast<float>(x + len * std::cos(a)),
                    static_cast<float>(y + len * std::sin(a)));
    const float ours = caster.cast(p1, p2), box2d = box2dRayCast(world, p1, p2);
    ASSERT_EQ(ours <= 1.0f, box2d <= 1.0f) << "ray " << i;
    if (box2d <= 1.0f) {
      ++hits;
      worst = std::max(worst, std::abs(range(ours, len) - range(box2d, len)));
    }
  }
  EXPECT_GT(hits, 5000);
  EXPECT_LE(worst, 1e-6);
  RecordProperty("worst_difference_m", std::to_string(worst));
}

TEST(SimRayCaster, LidarFansMatchBox2D) {
  b2World world(b2Vec2(0.0f, 0.0f));
  addStaticGeometry(world, testWorld());
  StaticRayCaster caster(world);
  Rng rng(11);
  const int n = 667;
  const double fov = 4.18879020478639, inc = fov / (n - 1);
  std::vector<b2Vec2> ends(n);
  std::vector<float> fractions(n);
  int hits = 0, rays = 0;
  double worst = 0.0;
  for (int scan = 0; scan < 300; ++scan) {
    // Origins all over the store, some right against a box face or corner.
    double x = rng.uniform(-15.0, 14.5), y = rng.uniform(-8.0, 7.5);
    if (scan % 10 == 0) {
      x = -3.5 - 1e-4 * scan;
      y = 0.5 + 1e-5 * scan;
    }  // at a shelf corner
    const double yaw = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const double len = scan % 3 == 0 ? 5.6 : rng.uniform(0.1, 12.0);
    const b2Vec2 origin(static_cast<float>(x), static_cast<float>(y));
    for (int i = 0; i < n; ++i) {
      const double a = yaw - fov / 2 + i * inc;
      ends[i].Set(static_cast<float>(origin.x + len * std::cos(a)),
                  static_cast<float>(origin.y + len * std::sin(a)));
    }
    RayFan fan{origin, ends.data(), n, yaw - fov / 2, inc, len};
    caster.castFan(fan, fractions.data());
    for (int i = 0; i < n; ++i) {
      const float box2d = box2dRayCast(world, origin, ends[i]);
      ASSERT_EQ(fractions[i] <= 1.0f, box2d <= 1.0f) << "scan " << scan << " ray " << i;
      ++rays;
      if (box2d <= 1.0f) {
        ++hits;
        worst = std::max(worst, std::abs(range(fractions[i], len) - range(box2d, len)));
      }
    }
  }
  EXPECT_EQ(rays, 300 * n);
  EXPECT_GT(hits, rays / 4);
  EXPECT_LE(worst, 1e-6);
  RecordProperty("worst_difference_m", std::to_string(worst));
  std::printf("fans: %d rays, %d hits, worst |ours - Box2D| = %.3g m\n", rays, hits, worst);
}

}  // namespace
}  // namespace ab
