// The robot's software loop; see robot_stack.hpp.
#include "core/stack/robot_stack.hpp"

#include <algorithm>

namespace ab {

RobotStack::RobotStack(const Scenario& scenario)
    : scenario_(scenario),
      odometry_(scenario.odometry),
      follower_(scenario.control, scenario.odometry) {}

// The compass is read only when odometry takes its heading from it: an unused sensor costs
// nothing and draws nothing from its noise stream.
CompassReading RobotStack::readCompass(SensorPort& sensors) const {
  return scenario_.odometry.heading == HeadingSource::Compass ? sensors.compass()
                                                              : CompassReading{};
}

void RobotStack::startRoute(SensorPort& sensors, std::vector<RoutePoint> route) {
  odometry_.reset(sensors.encoders(), readCompass(sensors));
  applied_ = {};
  follower_.start(std::move(route), {0.0, 0.0});
}

WheelCommand RobotStack::step(SensorPort& sensors, std::string* event) {
  odometry_.update(sensors.encoders(), readCompass(sensors), applied_);
  if (scenario_.robot.lidar.enabled) {
    if (const LidarScan* scan = sensors.lidar())
      for (double r : scan->ranges_m) lidar_min_range_m_ = std::min(lidar_min_range_m_, r);
  }
  applied_ = follower_.step(odometry_.pose(), odometry_.measuredSpeeds(),
                            scenario_.sim.control_step_s, event);
  return applied_;
}

std::vector<RoutePoint> waypointRoute(const MissionParams& mission) {
  std::vector<RoutePoint> route;
  for (const Waypoint& w : mission.waypoints)
    route.push_back({{w.x_m, w.y_m}, w.action >= 0, w.action});
  return route;
}

std::vector<RoutePoint> squareRoute(double side_m, bool clockwise) {
  const double s = clockwise ? -side_m : side_m;
  return {{{side_m, 0.0}}, {{side_m, s}}, {{0.0, s}}, {{0.0, 0.0}, true}};
}

}  // namespace ab
