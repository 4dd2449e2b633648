// Cross-track error: how far the true path strayed from the commanded route, the polyline
// through the waypoints. It measures the controller's tracking, not the odometry's drift.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "robot/geom/pose2.hpp"

namespace ab {

struct CrossTrackResult {
  double rmse_m = 0.0;  // RMS over positions of the distance to the route
  double max_m = 0.0;   // largest such distance
  std::size_t count = 0;
};

// Shortest distance from `p` to the polyline `route` (to its nearest segment, end points
// included). A single waypoint is a point; zero-length segments are points. Throws
// std::invalid_argument for an empty route (there is nothing to measure against).
double distanceToPolyline(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> route);

// Distance of every position in `path` (yaw ignored) from `route`. The route is a closed set:
// the distance is to the nearest point of any segment, not to the segment "currently" followed,
// so a path that cuts across to another leg of the route is not penalised for it.
// Empty path: rmse and max are NaN (not measured), count 0. Empty route: std::invalid_argument.
CrossTrackResult crossTrack(std::span<const Pose2> path, std::span<const Eigen::Vector2d> route);

}  // namespace ab
