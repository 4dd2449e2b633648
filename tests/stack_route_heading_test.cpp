// Tests for the route follower's stops with a heading: on a differential base whose wheels
// follow their commands through unequal first-order lags (the reference project's 6x), the robot
// comes to rest turned to the heading (and, with a position tolerance, on the point) for both
// controllers; stops without a heading keep the old behaviour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "robot/stack/route_follower.hpp"

namespace ab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.032;  // the reference project's control step

// A differential base with exact kinematics: each wheel follows its command through a
// first-order lag and the TIAGo acceleration limit, integrated in 1 ms steps. The follower gets
// the exact pose and the wheel speeds averaged over the control step, as encoders measure them.
struct LaggedBase {
  double tau_left_s = 0.6, tau_right_s = 0.1;
  double r = 0.0985, b = 0.4044, max_accel = 5.0762;
  Pose2 pose;
  double wl = 0.0, wr = 0.0;  // true wheel speeds

  WheelSpeeds apply(const WheelCommand& c) {
    constexpr int kSub = 32;
    const double h = kDt / kSub;
    double turned_l = 0.0, turned_r = 0.0;
    for (int i = 0; i < kSub; ++i) {
      wl += std::clamp((c.left_rad_s - wl) / tau_left_s, -max_accel, max_accel) * h;
      wr += std::clamp((c.right_rad_s - wr) / tau_right_s, -max_accel, max_accel) * h;
      const double v = 0.5 * r * (wl + wr), w = r * (wr - wl) / b;
      pose.x_m += v * h * std::cos(pose.yaw_rad + 0.5 * w * h);
      pose.y_m += v * h * std::sin(pose.yaw_rad + 0.5 * w * h);
      pose.yaw_rad = wrapAngle(pose.yaw_rad + w * h);
      turned_l += wl * h;
      turned_r += wr * h;
    }
    return {turned_l / kDt, turned_r / kDt};
  }
};

struct StopResult {
  bool stopped = false;
  int action = -2;
  Pose2 at_stop;  // when the follower reported the stop
  Pose2 later;    // 5 s after, with zero commands (coasting included)
  double t_s = 0.0;
};

// Follows `route` from the origin until the first stop is reported.
StopResult runToStop(const ControlParams& c, const std::vector<RoutePoint>& route,
                     LaggedBase base = {}) {
  OdometryParams o;
  RouteFollower follower(c, o);
  follower.start(route, {0.0, 0.0});
  WheelSpeeds measured;
  StopResult out;
  for (int i = 0; i < 10000 && !out.stopped; ++i) {  // 320 s
    measured = base.apply(follower.step(base.pose, measured, kDt, nullptr));
    out.t_s += kDt;
    if (const std::optional<int> a = follower.takeStop()) {
      out.stopped = true;
      out.action = *a;
    }
  }
  out.at_stop = base.pose;
  for (int i = 0; i < 156; ++i) base.apply({});
  out.later = base.pose;
  return out;
}

ControlParams controlFor(const std::string& kind) {
  ControlParams c;
  c.controller = kind;
  return c;
}

class RouteHeading : public testing::TestWithParam<std::string> {};

// 1.5 m ahead, then square to the left: the end pose's yaw is π/2 within the tolerance, both
// when the stop is reported and after the lagging wheel has coasted out.
TEST_P(RouteHeading, TurnsToTheHeadingUnderWheelLag) {
  const ControlParams c = controlFor(GetParam());
  const StopResult r = runToStop(c, {{{1.5, 0.0}, true, 1, kPi / 2}});
  ASSERT_TRUE(r.stopped);
  EXPECT_EQ(r.action, 1);
  EXPECT_LT(std::abs(wrapAngle(r.at_stop.yaw_rad - kPi / 2)), c.stop_heading_tolerance_rad);
  EXPECT_LT(std::abs(wrapAngle(r.later.yaw_rad - kPi / 2)), 2.0 * c.stop_heading_tolerance_rad);
  // Turning on the spot: the base stays where the controller stopped it (goal tolerance plus
  // what the unequal lags shift the axle centre during the slow turn).
  EXPECT_LT(std::hypot(r.later.x_m - 1.5, r.later.y_m), 0.2);
}

// The same stop with the lag on the other wheel and a heading across ±π (3π/4 = −5π/4).
TEST_P(RouteHeading, TurnsToTheHeadingWithTheOtherWheelLagging) {
  const ControlParams c = controlFor(GetParam());
  LaggedBase base;
  std::swap(base.tau_left_s, base.tau_right_s);
  const StopResult r = runToStop(c, {{{1.0, 1.0}, true, 0, -1.25 * kPi}}, base);
  ASSERT_TRUE(r.stopped);
  EXPECT_EQ(r.action, 0);
  EXPECT_LT(std::abs(wrapAngle(r.later.yaw_rad - 0.75 * kPi)), 2.0 * c.stop_heading_tolerance_rad);
}

// With a position tolerance the robot also creeps onto the point: within it after coasting.
TEST_P(RouteHeading, CreepsOntoThePointWithAPositionTolerance) {
  ControlParams c = controlFor(GetParam());
  c.stop_position_tolerance_m = 0.005;
  const StopResult r = runToStop(c, {{{2.0, 0.5}, true, 1, 0.0}});
  ASSERT_TRUE(r.stopped);
  EXPECT_LT(std::hypot(r.later.x_m - 2.0, r.later.y_m - 0.5), 0.006);
  EXPECT_LT(std::abs(wrapAngle(r.later.yaw_rad)), 2.0 * c.stop_heading_tolerance_rad);
}

INSTANTIATE_TEST_SUITE_P(BothControllers, RouteHeading,
                         testing::Values(std::string("bearing"), std::string("pure_pursuit")),
                         [](const auto& info) {
                           return info.param == std::string("bearing") ? "Bearing" : "PurePursuit";
                         });

// A stop without a heading ends as soon as the wheels are at rest, facing wherever the
// arrival left the robot: the same stop time and pose as with a heading that is already met.
TEST(RouteHeading, WithoutAHeadingTheStopEndsAtRest) {
  const ControlParams c = controlFor(std::string("bearing"));
  const StopResult plain = runToStop(c, {{{1.5, 0.0}, true, 0, std::nullopt}});
  ASSERT_TRUE(plain.stopped);
  const StopResult met = runToStop(c, {{{1.5, 0.0}, true, 0, plain.at_stop.yaw_rad}});
  ASSERT_TRUE(met.stopped);
  EXPECT_DOUBLE_EQ(met.t_s, plain.t_s);
  EXPECT_DOUBLE_EQ(met.at_stop.yaw_rad, plain.at_stop.yaw_rad);
  // With the reference project's 6x lag the arrival alone leaves the robot well off its line of
  // travel; that is what the heading turn is for.
  EXPECT_GT(std::abs(plain.at_stop.yaw_rad), 5.0 * c.stop_heading_tolerance_rad);
}

// A point behind the robot after an overshoot is reached by backing up, not by turning round.
// Both wheels lag 0.6 s: the reference project's controller coasts well past the point, straight
// on.
TEST(RouteHeading, BacksOntoAPointItOvershot) {
  ControlParams c = controlFor(std::string("bearing"));
  c.stop_position_tolerance_m = 0.005;
  OdometryParams o;
  RouteFollower follower(c, o);
  follower.start({{{1.0, 0.0}, true, 1, 0.0}}, {0.0, 0.0});
  LaggedBase base;
  base.tau_right_s = base.tau_left_s;
  WheelSpeeds measured;
  double farthest_m = 0.0, worst_yaw_rad = 0.0;
  bool stopped = false;
  for (int i = 0; i < 10000 && !stopped; ++i) {
    measured = base.apply(follower.step(base.pose, measured, kDt, nullptr));
    farthest_m = std::max(farthest_m, base.pose.x_m);
    worst_yaw_rad = std::max(worst_yaw_rad, std::abs(base.pose.yaw_rad));
    stopped = follower.takeStop().has_value();
  }
  ASSERT_TRUE(stopped);
  EXPECT_GT(farthest_m, 1.1);  // 0.49 m/s x 0.6 s of coasting
  EXPECT_LT(std::abs(base.pose.x_m - 1.0), 0.006);
  EXPECT_LT(worst_yaw_rad, 0.05);
}

}  // namespace
}  // namespace ab
