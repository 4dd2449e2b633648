// The lidar safety layer: the footprint's free travel along straight and curved motions (checked
// against a brute-force walk), a speed cap towards a return, a stop, a back-off and one replan
// request when a return is inside the margin ahead; a return beside the base stops an arc
// towards it; a remembered return behind the blind sector ends the back-off; a lagging wheel's
// travel during a turn on the spot is braked, on fast and slow wheels alike; nothing changes
// for motions that stay clear; a sweep limited to the layer's range fills its memory as a full
// one does.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "robot/rng/rng.hpp"
#include "robot/stack/safety_layer.hpp"

namespace ab {
namespace {

constexpr double kRadius = 0.272, kWheel = 0.0985, kTrack = 0.4044, kDt = 0.032;

// A 240° sweep from the lidar at (0.2, 0) seeing one return, on the ray nearest the bearing of
// (x, y) in the base frame, at that point's distance, and nothing else.
LidarScan scanWithPoint(double x, double y, double t_s = 0.0) {
  LidarScan s;
  s.t_s = t_s;
  s.angle_min_rad = -2.0 * std::numbers::pi / 3.0;
  s.angle_increment_rad = 4.0 * std::numbers::pi / 3.0 / 666.0;
  s.mount_x_m = 0.2;
  s.ranges_m.assign(667, std::numeric_limits<double>::infinity());
  const double a = std::atan2(y, x - s.mount_x_m);
  const int i = static_cast<int>(std::lround((a - s.angle_min_rad) / s.angle_increment_rad));
  s.ranges_m[static_cast<std::size_t>(i)] = std::hypot(x - s.mount_x_m, y);
  return s;
}

// The wheels as first-order lags (time constants in s) behind their commands.
struct LaggingWheels {
  double tau_left_s, tau_right_s;
  WheelSpeeds w;
  void step(const WheelCommand& c) {
    w.left_rad_s += (c.left_rad_s - w.left_rad_s) * (1.0 - std::exp(-kDt / tau_left_s));
    w.right_rad_s += (c.right_rad_s - w.right_rad_s) * (1.0 - std::exp(-kDt / tau_right_s));
  }
  // Dead reckoning of the base under the wheels' speeds.
  void move(Pose2* p) const {
    const double v = 0.5 * kWheel * (w.left_rad_s + w.right_rad_s);
    const double om = kWheel * (w.right_rad_s - w.left_rad_s) / kTrack;
    p->x_m += v * std::cos(p->yaw_rad) * kDt;
    p->y_m += v * std::sin(p->yaw_rad) * kDt;
    p->yaw_rad = wrapAngle(p->yaw_rad + om * kDt);
  }
};

// The least arc length at which a disc driven along the arc overlaps p, by walking it in
// 0.2 mm steps (infinity when it does not within max_m); a point the disc overlaps at the
// start counts only if the first step brings it nearer.
double walkedTravel_m(const Point2d& p, double direction, double curvature_1_m, double max_m) {
  double x = 0.0, y = 0.0, yaw = 0.0;
  const double ds = 2e-4;
  const double d0 = std::hypot(p.x_m, p.y_m);
  bool inside = d0 < kRadius;
  for (double s = 0.0; s < max_m; s += ds) {
    // Midpoint steps; curvature = yaw rate / signed speed.
    const double mid = yaw + 0.5 * direction * ds * curvature_1_m;
    x += direction * ds * std::cos(mid);
    y += direction * ds * std::sin(mid);
    yaw += direction * ds * curvature_1_m;
    const double d = std::hypot(p.x_m - x, p.y_m - y);
    if (inside) {
      if (s == 0.0 && d < d0) return 0.0;
      inside = d < kRadius;
      continue;
    }
    if (d < kRadius) return s;
  }
  return std::numeric_limits<double>::infinity();
}

// The shipped defaults.
SafetyParams shipped() { return SafetyParams{}; }

TEST(SafetyLayer, OnByDefault) { EXPECT_TRUE(shipped().enabled); }

TEST(SafetyLayer, StraightTravel) {
  EXPECT_NEAR(freeTravel_m({1.0, 0.0}, kRadius, 1.0, 0.0), 1.0 - kRadius, 1e-12);
  EXPECT_TRUE(std::isinf(freeTravel_m({1.0, 0.0}, kRadius, -1.0, 0.0)));  // ahead, backing
  EXPECT_NEAR(freeTravel_m({-1.0, 0.0}, kRadius, -1.0, 0.0), 1.0 - kRadius, 1e-12);
  EXPECT_TRUE(std::isinf(freeTravel_m({0.8, 0.3}, kRadius, 1.0, 0.0)));  // off the path
  const double side = freeTravel_m({0.8, 0.2}, kRadius, 1.0, 0.0);
  EXPECT_GT(side, 0.8 - kRadius);
  EXPECT_LT(side, 0.8);
  // Overlapping already: blocked when moving towards it, free when moving away.
  EXPECT_EQ(freeTravel_m({0.2, 0.1}, kRadius, 1.0, 0.0), 0.0);
  EXPECT_TRUE(std::isinf(freeTravel_m({0.2, 0.1}, kRadius, -1.0, 0.0)));
  // The whole-sweep gap from a scan.
  EXPECT_NEAR(frontGap_m(scanWithPoint(1.0, 0.0), kRadius, 1.0), 1.0 - kRadius, 1e-9);
}

TEST(SafetyLayer, ArcTravelMatchesAWalkAlongTheArc) {
  Rng rng(17);
  int finite = 0;
  for (int k = 0; k < 600; ++k) {
    const Point2d p{rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2)};
    if (std::hypot(p.x_m, p.y_m) < kRadius + 0.01) continue;  // walks disagree at the rim
    const double kappa = rng.uniform(-6.0, 6.0);
    const double direction = k % 2 == 0 ? 1.0 : -1.0;
    const double expect = walkedTravel_m(p, direction, kappa, 3.0);
    const double got = freeTravel_m(p, kRadius, direction, kappa);
    if (std::isinf(expect)) {
      EXPECT_TRUE(got > 3.0 - 1e-3) << p.x_m << " " << p.y_m << " k " << kappa;
    } else {
      ++finite;
      EXPECT_NEAR(got, expect, 3e-4) << p.x_m << " " << p.y_m << " k " << kappa;
    }
  }
  EXPECT_GT(finite, 60);
}

TEST(SafetyLayer, AReturnBesideTheBaseStopsAnArcTowardsIt) {
  // 1 cm beside the bumper on the left, a little ahead of the axle: driving straight passes it.
  const LidarScan side = scanWithPoint(0.12, kRadius + 0.01);
  EXPECT_TRUE(std::isinf(frontGap_m(side, kRadius, std::numbers::pi)));
  SafetyParams p = shipped();
  p.margin_m = 0.15;
  SafetyLayer layer(p, kRadius, kWheel, kTrack);
  std::string event;
  // Straight on, or an arc to the right, away from it: unchanged.
  WheelCommand c = layer.filter({3.0, 3.0}, &side, {3.0, 3.0}, {}, kDt, &event);
  EXPECT_EQ(c.left_rad_s, 3.0);
  c = layer.filter({4.0, 2.0}, &side, {4.0, 2.0}, {}, kDt, &event);
  EXPECT_EQ(c.left_rad_s, 4.0);
  EXPECT_TRUE(event.empty());
  // An arc to the left (radius 0.6 m) reaches it after 0.11 m, inside the margin: a stop.
  c = layer.filter({2.0, 4.0}, &side, {2.0, 4.0}, {}, kDt, &event);
  EXPECT_NEAR(layer.lastGap_m(), 0.111, 0.002);
  EXPECT_LT(c.left_rad_s + c.right_rad_s, 0.0);  // braking against the forward travel
  EXPECT_NE(event.find("safety stop"), std::string::npos);
  EXPECT_EQ(layer.stops(), 1);
}

TEST(SafetyLayer, StopsBacksOffAndAsksForAReplan) {
  const SafetyParams p = shipped();
  SafetyLayer layer(p, kRadius, kWheel, kTrack);
  // At 0.2 m/s, the left wheel lagging by 0.9 s: commanded to zero it would run on 9.5 cm.
  LaggingWheels wheels{0.9, 0.1, {2.0, 2.0}};
  Pose2 pose;
  const LidarScan near = scanWithPoint(kRadius + 0.05, 0.0);  // 5 cm ahead of the bumper
  std::string event;
  WheelCommand c = layer.filter({2.0, 2.0}, &near, wheels.w, pose, kDt, &event);
  EXPECT_LT(c.left_rad_s, 0.0);
  EXPECT_NE(event.find("safety stop"), std::string::npos);
  EXPECT_EQ(layer.stops(), 1);
  EXPECT_TRUE(layer.active());
  double t = kDt, start_x = 0.0, max_x = 0.0;
  bool reversed = false;
  int replans = 0;
  while (t < 30.0) {
    wheels.step(c);
    wheels.move(&pose);
    max_x = std::max(max_x, pose.x_m);
    t += kDt;
    c = layer.filter({2.0, 2.0}, nullptr, wheels.w, pose, kDt, nullptr);
    if (c.left_rad_s == -p.backoff_speed_rad_s && c.right_rad_s == -p.backoff_speed_rad_s) {
      EXPECT_GE(t, p.stop_s - 1e-9);
      reversed = true;
    }
    replans += layer.takeReplan();
    if (!layer.active()) break;
  }
  EXPECT_TRUE(reversed);
  EXPECT_FALSE(layer.active());
  EXPECT_EQ(replans, 1);
  EXPECT_EQ(layer.stops(), 1);
  // The braked run-on stays short of the return and the base ends backed off.
  EXPECT_LT(max_x - start_x, 0.05);
  EXPECT_LT(pose.x_m, -0.05);
}

TEST(SafetyLayer, AReturnBehindEndsTheBackOff) {
  SafetyLayer layer(shipped(), kRadius, kWheel, kTrack);
  // Facing -x the lidar sees a return 0.12 m beyond the bumper ...
  const LidarScan seen = scanWithPoint(kRadius + 0.12, 0.0, 0.0);
  layer.filter({}, &seen, {}, {0.0, 0.0, std::numbers::pi}, kDt, nullptr);
  // ... then the base has turned round: that return lies in the blind sector behind it, and a
  // return 3 cm ahead stops it.
  Pose2 pose{0.0, 0.0, 0.0};
  LaggingWheels wheels{0.1, 0.1, {2.0, 2.0}};
  const LidarScan ahead = scanWithPoint(kRadius + 0.03, 0.0, 0.1);
  WheelCommand c = layer.filter({2.0, 2.0}, &ahead, wheels.w, pose, kDt, nullptr);
  EXPECT_TRUE(layer.active());
  double min_x = 0.0;
  for (int k = 0; k < 1000 && layer.active(); ++k) {
    wheels.step(c);
    wheels.move(&pose);
    min_x = std::min(min_x, pose.x_m);
    c = layer.filter({2.0, 2.0}, nullptr, wheels.w, pose, kDt, nullptr);
  }
  EXPECT_FALSE(layer.active());
  EXPECT_TRUE(layer.takeReplan());
  // Without the return behind it backs off 0.15 m; with it, it stops short of the margin.
  EXPECT_GT(min_x, -(0.12 - shipped().margin_m) - 0.03);
  EXPECT_LT(min_x, -0.01);
}

TEST(SafetyLayer, TheBrakeSettlesFastAndSlowWheels) {
  for (const double tau_s : {0.005, 0.1, 0.9}) {
    SafetyLayer layer(shipped(), kRadius, kWheel, kTrack);
    const LidarScan near = scanWithPoint(kRadius + 0.05, 0.0);
    LaggingWheels wheels{tau_s, tau_s, {2.0, 2.0}};
    WheelCommand c = layer.filter({2.0, 2.0}, &near, wheels.w, {}, kDt, nullptr);
    int k = 0;
    for (; k < 1000 && layer.active(); ++k) {
      wheels.step(c);
      c = layer.filter({2.0, 2.0}, nullptr, wheels.w, {}, kDt, nullptr);
      EXPECT_LT(std::abs(c.left_rad_s), 5.0) << tau_s;
    }
    EXPECT_FALSE(layer.active()) << tau_s;
    EXPECT_TRUE(layer.takeReplan()) << tau_s;
  }
}

TEST(SafetyLayer, BrakesALaggingWheelsTravelDuringATurnOnTheSpot) {
  SafetyLayer layer(shipped(), kRadius, kWheel, kTrack);
  const LidarScan near = scanWithPoint(kRadius + 0.03, 0.0);
  // The mission turns on the spot; the lagging left wheel still runs forward.
  const WheelCommand turn{-2.0, 2.0};
  std::string event;
  const WheelCommand c = layer.filter(turn, &near, {2.0, 1.0}, {}, kDt, &event);
  // Both wheels against the forward travel: only the right one can cancel the left's run-on,
  // so the turn waits.
  EXPECT_LT(c.left_rad_s, 0.0);
  EXPECT_EQ(c.left_rad_s, c.right_rad_s);
  EXPECT_TRUE(event.empty());
  EXPECT_FALSE(layer.active());
  // Far from everything the same turn passes unchanged.
  SafetyLayer clear(shipped(), kRadius, kWheel, kTrack);
  const LidarScan far = scanWithPoint(2.0, 0.0);
  const WheelCommand d = clear.filter(turn, &far, {2.0, 1.0}, {}, kDt, nullptr);
  EXPECT_EQ(d.left_rad_s, -2.0);
  EXPECT_EQ(d.right_rad_s, 2.0);
}

TEST(SafetyLayer, RemembersReturnsWhileTheBaseMoves) {
  SafetyLayer layer(shipped(), kRadius, kWheel, kTrack);
  const LidarScan ahead = scanWithPoint(kRadius + 0.5, 0.0);
  layer.filter({2.0, 2.0}, &ahead, {2.0, 2.0}, {}, kDt, nullptr);
  EXPECT_NEAR(layer.lastGap_m(), 0.5, 1e-9);
  // 0.2 m on without a new sweep: the return is 0.2 m nearer.
  layer.filter({2.0, 2.0}, nullptr, {2.0, 2.0}, {0.2, 0.0, 0.0}, kDt, nullptr);
  EXPECT_NEAR(layer.lastGap_m(), 0.3, 1e-9);
}

TEST(SafetyLayer, SlowsDownTowardsAReturn) {
  const SafetyParams p = shipped();
  SafetyLayer layer(p, kRadius, kWheel, kTrack);
  const LidarScan ahead = scanWithPoint(kRadius + 0.3, 0.0);
  // Straight at it, the wheels still slow: at most (0.3 - margin) / reaction_s.
  const double cap_m_s = (0.3 - p.margin_m) / p.reaction_s;
  ASSERT_LT(cap_m_s, 5.0 * kWheel);
  WheelCommand c = layer.filter({5.0, 5.0}, &ahead, {1.0, 1.0}, {}, kDt, nullptr);
  EXPECT_NEAR(0.5 * kWheel * (c.left_rad_s + c.right_rad_s), cap_m_s, 1e-9);
  EXPECT_NEAR(c.right_rad_s, c.left_rad_s, 1e-12);
  EXPECT_FALSE(layer.active());
  // On an arc the wheels keep their ratio (the arc's curvature).
  c = layer.filter({4.0, 5.0}, nullptr, {1.0, 1.0}, {}, kDt, nullptr);
  EXPECT_NEAR(c.right_rad_s / c.left_rad_s, 1.25, 1e-12);
  // Slow enough already: unchanged.
  const WheelCommand slow = layer.filter({1.0, 1.0}, nullptr, {1.0, 1.0}, {}, kDt, nullptr);
  EXPECT_EQ(slow.left_rad_s, 1.0);
  // Travelling faster than the cap (at 0.49 m/s): braked below it, brake_gain x the excess.
  c = layer.filter({5.0, 5.0}, nullptr, {5.0, 5.0}, {}, kDt, nullptr);
  const double excess_rad_s = 5.0 - cap_m_s / kWheel;
  EXPECT_NEAR(c.left_rad_s, cap_m_s / kWheel - p.brake_gain * excess_rad_s, 1e-9);
  EXPECT_EQ(c.left_rad_s, c.right_rad_s);
  EXPECT_EQ(layer.stops(), 0);
}

TEST(SafetyLayer, ASweepLimitedToItsRangeServesItAsAFullOne) {
  // Returns all round near the edge of the memory's range; the same sweep cut at the layer's
  // range keeps exactly the same returns in the memory.
  LidarScan full = scanWithPoint(1.0, 0.0);
  Rng rng(3);
  for (double& r : full.ranges_m) r = rng.uniform(0.9, 1.6);
  const SafetyParams p = shipped();
  const SafetyLayer layer(p, kRadius, kWheel, kTrack);
  const double range_m = layer.neededRange_m(full.mount_x_m, full.mount_y_m);
  LidarScan cut = full;
  int dropped = 0;
  for (double& r : cut.ranges_m)
    if (r > range_m) {
      r = std::numeric_limits<double>::infinity();
      ++dropped;
    }
  EXPECT_GT(dropped, 50);
  ReturnMemory from_full(p.memory_s, p.memory_range_m), from_cut(p.memory_s, p.memory_range_m);
  from_full.add(full, {}, p.sector_half_angle_rad);
  from_cut.add(cut, {}, p.sector_half_angle_rad);
  std::vector<Point2d> a, b;
  from_full.inBaseFrame({}, &a);
  from_cut.inBaseFrame({}, &b);
  ASSERT_GT(a.size(), 100u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x_m, b[i].x_m);
    EXPECT_EQ(a[i].y_m, b[i].y_m);
  }
}

TEST(SafetyLayer, LeavesClearMotionsAlone) {
  SafetyLayer layer(shipped(), kRadius, kWheel, kTrack);
  const LidarScan near = scanWithPoint(kRadius + 0.03, 0.0);
  // Turning on the spot (the wheels following) and reversing away are passed through.
  WheelCommand c = layer.filter({-2.0, 2.0}, &near, {-2.0, 2.0}, {}, kDt, nullptr);
  EXPECT_EQ(c.left_rad_s, -2.0);
  c = layer.filter({-1.0, -1.0}, &near, {-1.0, -1.0}, {}, kDt, nullptr);
  EXPECT_EQ(c.right_rad_s, -1.0);
  // Far away: forward passes too, even at speed (0.9 m > margin + 0.49 m/s x reaction_s).
  SafetyLayer open(shipped(), kRadius, kWheel, kTrack);
  const LidarScan far = scanWithPoint(kRadius + 0.9, 0.0);
  c = open.filter({5.0, 5.0}, &far, {5.0, 5.0}, {}, kDt, nullptr);
  EXPECT_EQ(c.left_rad_s, 5.0);
  EXPECT_EQ(layer.stops() + open.stops(), 0);
  // Switched off, nothing is ever stopped.
  SafetyParams off;
  off.enabled = false;
  SafetyLayer none(off, kRadius, kWheel, kTrack);
  c = none.filter({3.0, 3.0}, &near, {3.0, 3.0}, {}, kDt, nullptr);
  EXPECT_EQ(c.left_rad_s, 3.0);
}

}  // namespace
}  // namespace ab
