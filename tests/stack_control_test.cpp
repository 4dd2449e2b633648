// Tests for robot/stack controllers and route following: the reference project's bearing logic and
// velocity matching, and both controllers driving an ideal unicycle (exact kinematics) along a
// route.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "robot/stack/bearing_controller.hpp"
#include "robot/stack/pursuit_controller.hpp"
#include "robot/stack/route_follower.hpp"
#include "robot/stack/wheel_sync.hpp"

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
  // Behind, just across ±π: the reference project's angle_check picks the nearer way round.
  in.pose.yaw_rad = 3.1;
  in.target = {-1.0, -0.1};  // bearing ≈ -3.04, nearer by turning left
  cmd = ctl.step(in);
  EXPECT_GT(cmd.right_rad_s, 0.0);
}

TEST(VelocityMatching, TheFasterWheelIsCommandedTheSlowerOnesSpeedAsTheCodeCommittedIt) {
  ControlParams c;
  const WheelCommand equal{5.0, 5.0};
  // Right faster: the right wheel gets the left's absolute measured speed plus 0.1.
  WheelCommand out = matchWheelSpeeds(equal, {1.0, 4.0}, c);
  EXPECT_EQ(out.left_rad_s, 5.0);
  EXPECT_DOUBLE_EQ(out.right_rad_s, 1.1);
  // Left faster: the code's elif sends the left wheel the right's speed plus 0.1.
  out = matchWheelSpeeds(equal, {4.0, 1.0}, c);
  EXPECT_DOUBLE_EQ(out.left_rad_s, 1.1);
  EXPECT_EQ(out.right_rad_s, 5.0);
  out = matchWheelSpeeds(equal, {3.0, 3.05}, c);  // within the code's 0.1 rad/s: unchanged
  EXPECT_EQ(out.left_rad_s, 5.0);
  EXPECT_EQ(out.right_rad_s, 5.0);
  out = matchWheelSpeeds(equal, {3.0, 3.2}, c);  // past it: matched
  EXPECT_DOUBLE_EQ(out.right_rad_s, 3.1);
  out = matchWheelSpeeds({-2.0, 2.0}, {0.0, 2.0}, c);  // turning: not applied
  EXPECT_EQ(out.left_rad_s, -2.0);
  EXPECT_EQ(out.right_rad_s, 2.0);
  out = matchWheelSpeeds({0.0, 0.0}, {0.0, 2.0}, c);  // stopped: not applied
  EXPECT_EQ(out.right_rad_s, 0.0);
  // Right after a spin the left wheel still turns backwards: it is the slower one (the signed
  // comparison), and the right wheel gets its absolute speed, 1.5 + 0.1.
  out = matchWheelSpeeds(equal, {-1.5, 2.0}, c);
  EXPECT_EQ(out.left_rad_s, 5.0);
  EXPECT_DOUBLE_EQ(out.right_rad_s, 1.6);
  // The tolerance and the offset are the scenario's.
  ControlParams tight = c;
  tight.matching_tolerance_rad_s = 0.01;
  tight.matching_offset_rad_s = 0.2;
  out = matchWheelSpeeds(equal, {4.9, 5.0}, tight);
  EXPECT_DOUBLE_EQ(out.right_rad_s, 5.1);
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

void driveRoute(const std::string& kind) {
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

TEST(RouteFollower, BearingControllerDrivesTheSquareRoute) { driveRoute(std::string("bearing")); }
TEST(RouteFollower, PursuitControllerDrivesTheSquareRoute) {
  driveRoute(std::string("pure_pursuit"));
}

// From rest, a look-ahead point 45° off the heading (under the 0.8 rad turn-on-the-spot
// threshold while moving) is first turned to on the spot; at 0.2 rad the base drives off.
TEST(PursuitController, FromRestTurnsOnTheSpotAboveTheAlignAngle) {
  ControlParams c;
  OdometryParams o;
  ControlInput in;
  in.target = {1.0, 1.0};
  in.segment_start = {0.0, 0.0};
  in.dt_s = 0.032;
  PursuitController turned(c, o);
  WheelCommand cmd = turned.step(in);
  EXPECT_LT(cmd.left_rad_s, 0.0);
  EXPECT_GT(cmd.right_rad_s, 0.0);
  EXPECT_NEAR(cmd.left_rad_s, -cmd.right_rad_s, 1e-12);
  // The old behaviour (align_first_rad at the moving threshold): an arc, both wheels forward.
  ControlParams arc = c;
  arc.align_first_rad = 0.8;
  cmd = PursuitController(arc, o).step(in);
  EXPECT_GT(cmd.left_rad_s, 0.0);
  EXPECT_GT(cmd.right_rad_s, cmd.left_rad_s);
  in.target = {1.0, std::tan(0.2)};
  cmd = PursuitController(c, o).step(in);
  EXPECT_GT(cmd.left_rad_s, 0.0);
  EXPECT_GT(cmd.right_rad_s, cmd.left_rad_s);
}

TEST(WheelSync, TheFasterWheelWaitsForTheSlowerOnesProgress) {
  // Left at 1 of 5 rad/s, right at 4: both are held to (1 + 0.3) / 5 of their set-points.
  EXPECT_DOUBLE_EQ(wheelSyncShare({5.0, 5.0}, {1.0, 4.0}, 0.3), 1.3 / 5.0);
  // A turn on the spot: progress counts in each wheel's own direction.
  EXPECT_DOUBLE_EQ(wheelSyncShare({-2.0, 2.0}, {-0.5, 1.9}, 0.3), 0.8 / 2.0);
  // A wheel still turning the wrong way has made no progress: only the lead is allowed.
  EXPECT_DOUBLE_EQ(wheelSyncShare({2.0, 2.0}, {-1.0, 2.0}, 0.3), 0.3 / 2.0);
  // Both at their set-points (or past them), or set-points within the lead: no scaling.
  EXPECT_EQ(wheelSyncShare({5.0, 5.0}, {5.0, 5.2}, 0.3), 1.0);
  EXPECT_EQ(wheelSyncShare({0.2, -0.1}, {0.0, 0.0}, 0.3), 1.0);
}

// Wheels with a first-order lag and each its own acceleration limit, the left one a sixth of the
// right's (the built-in store's weak left motor), integrated at the control step.
struct LaggingRobot : IdealRobot {
  WheelSpeeds speed;
  void drive(const WheelCommand& c, double dt) {
    const double tau_s[2] = {0.6, 0.1}, accel_rad_s2[2] = {5.0762 / 6.0, 5.0762};
    const double cmd[2] = {c.left_rad_s, c.right_rad_s};
    double* w[2] = {&speed.left_rad_s, &speed.right_rad_s};
    for (int i = 0; i < 2; ++i) {
      const double a = std::clamp((cmd[i] - *w[i]) / tau_s[i], -accel_rad_s2[i], accel_rad_s2[i]);
      *w[i] += a * dt;
    }
    apply({speed.left_rad_s, speed.right_rad_s}, dt);
  }
};

// A turn on the spot towards a point behind the base, with the weak left motor: the right wheel
// waits for the left, so the base turns about its centre instead of swinging about the slow
// wheel (which would carry the centre up to half the track, 0.2 m, off its spot).
TEST(PursuitController, TurnsOnTheSpotWithAWeakMotor) {
  ControlParams c;
  OdometryParams o;
  PursuitController ctl(c, o);
  LaggingRobot robot;
  ControlInput in;
  in.segment_start = {0.0, 0.0};
  in.target = {-2.0, 0.5};
  in.dt_s = 0.032;
  double max_off_m = 0.0;
  for (int i = 0; i < 400; ++i) {
    in.pose = robot.pose;
    in.measured = robot.speed;
    robot.drive(ctl.step(in), in.dt_s);
    const double bearing =
        std::atan2(in.target.y_m - robot.pose.y_m, in.target.x_m - robot.pose.x_m);
    if (std::abs(wrapAngle(bearing - robot.pose.yaw_rad)) < 0.05) break;
    max_off_m = std::max(max_off_m, std::hypot(robot.pose.x_m, robot.pose.y_m));
  }
  EXPECT_LT(max_off_m, 0.06);
}

// The forward speed (from the command of an ideal robot) when the follower passes the corner
// of a route turning 90° at (2, 0), and how far past the corner's line x = 2 the base gets.
struct CornerPass {
  double speed_m_s = -1.0;
  double max_x_m = 0.0;
};
CornerPass passCorner(const ControlParams& c) {
  OdometryParams o;
  RouteFollower follower(c, o);
  follower.start({{{2.0, 0.0}}, {{2.0, 2.0}, true}}, {0.0, 0.0});
  IdealRobot robot;
  WheelCommand last;
  CornerPass out;
  for (int i = 0; i < 5000 && !follower.done(); ++i) {
    last = follower.step(robot.pose, {last.left_rad_s, last.right_rad_s}, 0.032, nullptr);
    robot.apply(last, 0.032);
    out.max_x_m = std::max(out.max_x_m, robot.pose.x_m);
    if (follower.reached() == 1 && out.speed_m_s < 0.0)
      out.speed_m_s = 0.5 * o.wheel_radius_m * (last.left_rad_s + last.right_rad_s);
  }
  EXPECT_TRUE(follower.done());
  return out;
}

// A turn sharper than corner_slow_rad is approached as a stop: the stop's ramp leaves at most
// 2/s × 0.05 m = 0.1 m/s within the 0.05 m goal tolerance (plus what the wheel loops add), and
// the base turns where the corner is. Without it the base comes at the full 0.49 m/s and turns as
// fast as its wheels allow: the outer wheel's set-point jumps, and as the ideal robot's "measured"
// speeds are its last commands, the wheel synchronisation (wheel_sync.hpp) lets the outer wheel
// gain only 0.3 rad/s per step and holds both wheels back meanwhile, so the base still passes at
// about half speed.
TEST(RouteFollower, SlowsDownForASharpTurn) {
  ControlParams c;
  c.controller = std::string("pure_pursuit");
  const CornerPass slow = passCorner(c);
  EXPECT_LT(slow.speed_m_s, 0.12);
  EXPECT_LT(slow.max_x_m, 2.05);
  c.corner_slow_rad = 2.0;  // above the 90° turn: passed at speed
  const CornerPass fast = passCorner(c);
  EXPECT_GT(fast.speed_m_s, 0.2);
  EXPECT_GT(fast.speed_m_s, 2.0 * slow.speed_m_s);
}

}  // namespace
}  // namespace ab
