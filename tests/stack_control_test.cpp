// Tests for core/stack controllers and route following: the seed's bearing logic and velocity
// matching, and both controllers driving an ideal unicycle (exact kinematics) along a route.
#include <gtest/gtest.h>

#include <cmath>

#include "core/stack/bearing_controller.hpp"
#include "core/stack/route_follower.hpp"

namespace ab {
namespace {

TEST(BearingController, TurnsTowardsTheTargetThenDrives) {
  ControlParams c;
  BearingController ctl(c);
  ControlInput in;
  in.target = {0.0, 1.0};  // straight to the left: turn left
  WheelCommand cmd = ctl.step(in);
  EXPECT_LT(cmd.left_rad_s, 0.0);
  EXPECT_GT(cmd.right_rad_s, 0.0);
  in.target = {0.0, -1.0};  // to the right
  cmd = ctl.step(in);
  EXPECT_GT(cmd.left_rad_s, 0.0);
  EXPECT_LT(cmd.right_rad_s, 0.0);
  in.target = {1.0, 0.04};  // bearing 0.04 rad < 0.05: drive
  cmd = ctl.step(in);
  EXPECT_EQ(cmd.left_rad_s, c.drive_speed_rad_s);
  EXPECT_EQ(cmd.right_rad_s, c.drive_speed_rad_s);
  // Behind, just across ±π: the seed's angle_check picks the nearer way round.
  in.pose.yaw_rad = 3.1;
  in.target = {-1.0, -0.1};  // bearing ≈ -3.04, nearer by turning left
  cmd = ctl.step(in);
  EXPECT_GT(cmd.right_rad_s, 0.0);
}

TEST(VelocityMatching, FasterWheelIsCommandedTheSlowerOnesSpeed) {
  ControlParams c;
  const WheelCommand equal{5.0, 5.0};
  WheelCommand out = matchWheelSpeeds(equal, {1.0, 4.0}, c);  // right is faster
  EXPECT_EQ(out.left_rad_s, 5.0);
  EXPECT_DOUBLE_EQ(out.right_rad_s, 1.1);
  out = matchWheelSpeeds(equal, {4.0, 1.0}, c);
  EXPECT_DOUBLE_EQ(out.left_rad_s, 1.1);
  out = matchWheelSpeeds(equal, {3.0, 3.3}, c);  // within the 0.5 rad/s tolerance: unchanged
  EXPECT_EQ(out.left_rad_s, 5.0);
  EXPECT_EQ(out.right_rad_s, 5.0);
  out = matchWheelSpeeds({-2.0, 2.0}, {0.0, 2.0}, c);  // turning: not applied
  EXPECT_EQ(out.left_rad_s, -2.0);
  // A wheel still turning backwards after a spin has made no progress: the other waits at the
  // offset instead of being sent backwards too.
  out = matchWheelSpeeds(equal, {-1.5, 1.5}, c);
  EXPECT_EQ(out.left_rad_s, 5.0);
  EXPECT_DOUBLE_EQ(out.right_rad_s, 0.1);
  // Near the commanded speed the offset must not push the faster wheel past the command.
  ControlParams tight = c;
  tight.matching_tolerance_rad_s = 0.01;
  out = matchWheelSpeeds(equal, {4.95, 5.0}, tight);
  EXPECT_EQ(out.right_rad_s, 5.0);
}

// Ideal unicycle with wheels that follow the command at once: checks the route logic and the
// controllers' geometry without any simulator.
struct IdealRobot {
  Pose2 pose;
  double r = 0.0985, b = 0.4044;
  void apply(const WheelCommand& c, double dt) {
    const double v = 0.5 * r * (c.left_rad_s + c.right_rad_s);
    const double w = r * (c.right_rad_s - c.left_rad_s) / b;
    pose.x_m += v * dt * std::cos(pose.yaw_rad + 0.5 * w * dt);
    pose.y_m += v * dt * std::sin(pose.yaw_rad + 0.5 * w * dt);
    pose.yaw_rad = wrapAngle(pose.yaw_rad + w * dt);
  }
};

void driveRoute(ControllerKind kind) {
  ControlParams c;
  c.controller = kind;
  OdometryParams o;
  RouteFollower follower(c, o);
  const std::vector<RoutePoint> route = {
      {{2.0, 0.0}}, {{2.0, 2.0}, true, 1}, {{0.0, 2.0}}, {{0.0, 0.0}, true}};
  follower.start(route, {0.0, 0.0});
  IdealRobot robot;
  WheelCommand last;
  int steps = 0;
  while (!follower.done() && steps < 20000) {
    const WheelSpeeds measured{last.left_rad_s, last.right_rad_s};
    last = follower.step(robot.pose, measured, 0.032, nullptr);
    robot.apply(last, 0.032);
    ++steps;
  }
  ASSERT_TRUE(follower.done()) << "route not finished";
  EXPECT_EQ(follower.reached(), 4);
  EXPECT_LT(std::hypot(robot.pose.x_m, robot.pose.y_m), c.goal_tolerance_m);
}

TEST(RouteFollower, BearingControllerDrivesTheSquareRoute) { driveRoute(ControllerKind::Bearing); }
TEST(RouteFollower, PursuitControllerDrivesTheSquareRoute) {
  driveRoute(ControllerKind::PurePursuit);
}

}  // namespace
}  // namespace ab
