// The robot's software for one episode: reads sensors through the SensorPort, keeps odometry,
// follows its route and returns wheel commands. It never sees the simulator's ground truth.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/io/sensor_port.hpp"
#include "core/scenario/scenario.hpp"
#include "core/stack/odometry.hpp"
#include "core/stack/route_follower.hpp"

namespace ab {

class RobotStack {
 public:
  explicit RobotStack(const Scenario& scenario);

  // Resets odometry at the robot's current place and starts following `route` from there.
  void startRoute(SensorPort& sensors, std::vector<RoutePoint> route);
  // One control step: read sensors, update odometry, return the command for the next interval.
  // `event` receives mission events (may be empty).
  WheelCommand step(SensorPort& sensors, std::string* event);

  bool routeDone() const { return follower_.done(); }
  int pointsReached() const { return follower_.reached(); }
  const Pose2& odometryPose() const { return odometry_.pose(); }
  double lidarMinRange_m() const { return lidar_min_range_m_; }

 private:
  CompassReading readCompass(SensorPort& sensors) const;

  const Scenario& scenario_;
  Odometry odometry_;
  RouteFollower follower_;
  WheelCommand applied_;
  double lidar_min_range_m_ = std::numeric_limits<double>::infinity();
};

// The mission's waypoints (odometry frame) as a route: grasp waypoints (action ≥ 0) are stops.
std::vector<RoutePoint> waypointRoute(const MissionParams& mission);

// One UMBmark run: the L × L square from the origin facing +x, clockwise = right turns.
std::vector<RoutePoint> squareRoute(double side_m, bool clockwise);

}  // namespace ab
