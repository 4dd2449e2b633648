// RobotKnowledge: everything the robot's software may know before it starts, and nothing else.
// A real robot is given the store's floor plan, its own datasheet (as it believes it to be), the
// pose it is put down at and the mission it is to do; it is never told where the blocks are or
// how its wheels truly behave. Only the batch layer builds this from a scenario
// (sim/episode/robot_knowledge_builder.hpp); the robot's side cannot include the scenario. How
// the built-in stack is tuned is not knowledge: those are the built-in parts' own settings
// (robot/stack/stack_settings.hpp), handed to them through their parameters.
#pragma once

#include "robot/api/camera_params.hpp"
#include "robot/api/mission_params.hpp"
#include "robot/api/store_plan.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

// commands = the reference project's first, drifting version
enum class OdometrySource { Encoders, Commands };
enum class HeadingSource { Encoders, Compass };

// The odometry section: the wheel radius and track the robot believes (the simulated wheels
// may differ) and how it integrates them.
struct OdometryParams {
  OdometrySource source = OdometrySource::Encoders;
  HeadingSource heading = HeadingSource::Encoders;
  // Believed; the reference project's MAX_SPEED_MS / MAX_SPEED = 0.0904.
  double wheel_radius_m = 0.0985;
  double track_m = 0.4044;  // believed AXLE_LENGTH
  double left_gain = 1.0;   // per-wheel distance corrections (UMBmark c_L, c_R)
  double right_gain = 1.0;
};

// The lidar as its datasheet describes it. A sweep carries the same geometry (LidarScan).
struct LidarGeometry {
  bool present = true;  // false: the robot has no lidar, lidar() never returns a sweep
  int rays = 667;
  double fov_rad = 4.18879020478639;
  double range_min_m = 0.02;
  double range_max_m = 5.6;
  double rate_hz = 10.0;     // sweeps per simulated second
  double mount_x_m = 0.202;  // sensor origin in the base frame
  double mount_y_m = 0.0;
};

// The robot's own model as it believes it to be (the simulated robot may differ: wheel
// diameters, track, lags). The arm's kinematics are the TIAGo Steel model (robot/arm/arm_model.hpp).
struct BelievedRobot {
  double footprint_radius_m = 0.272;  // the base's bumper radius
  OdometryParams odometry;            // believed wheel radius and track, odometry settings
  LidarGeometry lidar;
  CameraParams camera;  // head camera intrinsics, frame rate, head and torso pose
};

struct RobotKnowledge {
  StorePlan store;  // walls, shelves with their board heights, tables; no blocks or items
  Pose2 start;      // where the robot is told it starts (world frame)
  BelievedRobot robot;
  double control_step_s = 0.032;  // the robot's software is stepped at this period
  MissionParams mission;          // what it is asked to do
};

}  // namespace ab
