// Drives a route of points in the odometry frame with a controller: segment by segment, coming
// to rest (both measured wheel speeds zero, the seed's Stop state) where a point asks for it.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/stack/controller.hpp"

namespace ab {

struct RoutePoint {
  Point2 at;
  bool stop = false;  // come to rest here before going on (grasp waypoints, the route's end)
  int action = -1;    // the seed's waypoint action, carried for the mission
  // A stop point with a heading (route frame): after arriving, turn on the spot to it before
  // coming to rest (a grasp needs the base square to the shelf).
  std::optional<double> heading_rad;
};

class RouteFollower {
 public:
  RouteFollower(const ControlParams& control, const OdometryParams& odometry);

  // Starts following `route` from the robot's current belief `from`.
  void start(std::vector<RoutePoint> route, const Point2& from);
  // One control step. `event` is set to a short text when a point is reached or a stop ends.
  WheelCommand step(const Pose2& pose, const WheelSpeeds& measured, double dt_s,
                    std::string* event);

  bool done() const { return index_ >= route_.size() && !halting_; }
  // The action of the point where the robot has just come to rest (once per stop), else
  // nullopt. The mission acts on it (the seed's grasp) before stepping the follower again.
  std::optional<int> takeStop() { return std::exchange(stopped_action_, std::nullopt); }
  int reached() const { return reached_; }

 private:
  bool reachedCurrent(const Pose2& pose) const;

  ControlParams control_;
  std::unique_ptr<Controller> controller_;
  std::vector<RoutePoint> route_;
  std::size_t index_ = 0;
  Point2 segment_start_;
  bool halting_ = false;
  int reached_ = 0;
  std::optional<int> stopped_action_;
};

}  // namespace ab
