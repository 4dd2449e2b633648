// The lidar safety layer: the footprint's gap to returns ahead; a speed cap towards an obstacle;
// a stop, a back-off of the set distance and one replan request when it is nearer than the
// margin while driving forward; nothing while turning on the spot, reversing or with the
// obstacle off the path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/stack/safety_layer.hpp"

namespace ab {
namespace {

constexpr double kRadius = 0.272;

// A 240° sweep from the lidar at (0.2, 0) seeing one return, on the ray nearest the bearing of
// (x, y) in the base frame, at that point's distance, and nothing else.
LidarScan scanWithPoint(double x, double y) {
  LidarScan s;
  s.angle_min_rad = -2.0 * std::numbers::pi / 3.0;
  s.angle_increment_rad = 4.0 * std::numbers::pi / 3.0 / 666.0;
  s.mount_x_m = 0.2;
  s.ranges_m.assign(667, std::numeric_limits<double>::infinity());
  const double a = std::atan2(y, x - s.mount_x_m);
  const int i = static_cast<int>(std::lround((a - s.angle_min_rad) / s.angle_increment_rad));
  s.ranges_m[static_cast<std::size_t>(i)] = std::hypot(x - s.mount_x_m, y);
  return s;
}

// The shipped defaults with the layer on (it is off by default).
SafetyParams switchedOn() {
  SafetyParams p;
  p.enabled = true;
  return p;
}

TEST(SafetyLayer, FrontGap) {
  const LidarScan ahead = scanWithPoint(1.0, 0.0);
  EXPECT_NEAR(frontGap_m(ahead, kRadius, 1.0), 1.0 - kRadius, 1e-9);
  // Off the footprint's path: the disc passes it.
  EXPECT_TRUE(std::isinf(frontGap_m(scanWithPoint(0.8, 0.35), kRadius, 1.0)));
  // In the path but off to the side: the disc touches it later than a point dead ahead.
  const double side = frontGap_m(scanWithPoint(0.8, 0.2), kRadius, 1.0);
  EXPECT_GT(side, 0.8 - kRadius);
  EXPECT_LT(side, 0.8);
}

TEST(SafetyLayer, StopsBacksOffAndAsksForAReplan) {
  SafetyParams p = switchedOn();
  SafetyLayer layer(p, kRadius, 0.0985);
  const LidarScan near = scanWithPoint(kRadius + 0.03, 0.0);  // 3 cm ahead of the bumper
  const WheelCommand forward{3.0, 3.0};
  std::string event;
  const double dt = 0.032;
  // Moving forward at 3 rad/s: the first sweep stops it.
  WheelCommand c = layer.filter(forward, &near, {3.0, 3.0}, dt, &event);
  EXPECT_EQ(c.left_rad_s, 0.0);
  EXPECT_EQ(c.right_rad_s, 0.0);
  EXPECT_NE(event.find("safety stop"), std::string::npos);
  EXPECT_EQ(layer.stops(), 1);
  EXPECT_TRUE(layer.active());
  // It stays stopped for stop_s, then reverses; the wheels follow the command at once here.
  double t = dt, backed = 0.0;
  WheelSpeeds speeds{0.0, 0.0};
  bool reversed = false;
  while (layer.active() && t < 30.0) {
    c = layer.filter(forward, nullptr, speeds, dt, nullptr);
    if (c.left_rad_s < 0.0) {
      EXPECT_GE(t, p.stop_s - 1e-9);
      EXPECT_EQ(c.left_rad_s, -p.backoff_speed_rad_s);
      EXPECT_EQ(c.right_rad_s, -p.backoff_speed_rad_s);
      reversed = true;
    }
    EXPECT_FALSE(layer.takeReplan() && layer.active());
    speeds = {c.left_rad_s, c.right_rad_s};
    backed -= 0.0985 * std::min(c.left_rad_s, 0.0) * dt;
    t += dt;
  }
  EXPECT_TRUE(reversed);
  EXPECT_FALSE(layer.active());
  EXPECT_GE(backed, p.backoff_m);
  EXPECT_LT(backed, p.backoff_m + 0.01);
}

TEST(SafetyLayer, ReplanOnceAfterTheBackOff) {
  SafetyParams p = switchedOn();
  p.stop_s = 0.0;
  SafetyLayer layer(p, kRadius, 0.0985);
  const LidarScan near = scanWithPoint(kRadius + 0.03, 0.0);
  layer.filter({3.0, 3.0}, &near, {0.0, 0.0}, 0.032, nullptr);
  WheelSpeeds speeds{0.0, 0.0};
  int replans = 0;
  for (int k = 0; k < 500; ++k) {
    const WheelCommand c = layer.filter({3.0, 3.0}, nullptr, speeds, 0.032, nullptr);
    speeds = {c.left_rad_s, c.right_rad_s};
    replans += layer.takeReplan();
  }
  EXPECT_EQ(replans, 1);
  EXPECT_EQ(layer.stops(), 1);  // no new sweep: the old one is not judged again
}

TEST(SafetyLayer, SlowsDownTowardsAnObstacle) {
  SafetyParams p = switchedOn();
  SafetyLayer layer(p, kRadius, 0.0985);
  const LidarScan ahead = scanWithPoint(kRadius + 0.3, 0.0);
  // (0.3 - 0.06) m / 1.5 s = 0.16 m/s at most; the wheels keep their ratio (the curve).
  const WheelCommand c = layer.filter({4.0, 6.0}, &ahead, {4.0, 6.0}, 0.032, nullptr);
  EXPECT_NEAR(0.5 * 0.0985 * (c.left_rad_s + c.right_rad_s), 0.16, 1e-9);
  EXPECT_NEAR(c.right_rad_s / c.left_rad_s, 1.5, 1e-12);
  EXPECT_FALSE(layer.active());
  EXPECT_EQ(layer.stops(), 0);
  // Slow enough already: unchanged.
  const WheelCommand slow = layer.filter({1.0, 1.0}, nullptr, {1.0, 1.0}, 0.032, nullptr);
  EXPECT_EQ(slow.left_rad_s, 1.0);
}

TEST(SafetyLayer, LeavesOtherMotionsAlone) {
  SafetyLayer layer(switchedOn(), kRadius, 0.0985);
  const LidarScan near = scanWithPoint(kRadius + 0.03, 0.0);
  // Turning on the spot and reversing are passed through.
  WheelCommand c = layer.filter({-2.0, 2.0}, &near, {-2.0, 2.0}, 0.032, nullptr);
  EXPECT_EQ(c.left_rad_s, -2.0);
  c = layer.filter({-1.0, -1.0}, &near, {-1.0, -1.0}, 0.032, nullptr);
  EXPECT_EQ(c.right_rad_s, -1.0);
  // Far away: forward passes too, even at speed (margin 0.06 + 0.49 m/s x 1.5 s).
  const LidarScan far = scanWithPoint(kRadius + 0.9, 0.0);
  c = layer.filter({5.0, 5.0}, &far, {5.0, 5.0}, 0.032, nullptr);
  EXPECT_EQ(c.left_rad_s, 5.0);
  EXPECT_EQ(layer.stops(), 0);
  // Switched off, nothing is ever stopped.
  SafetyParams off;
  off.enabled = false;
  SafetyLayer none(off, kRadius, 0.0985);
  c = none.filter({3.0, 3.0}, &near, {3.0, 3.0}, 0.032, nullptr);
  EXPECT_EQ(c.left_rad_s, 3.0);
}

}  // namespace
}  // namespace ab
