// Trajectory length: the distance travelled along a sequence of positions (yaw is ignored), and
// the running distance that KITTI-style relative errors measure their segments on.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "robot/geom/pose2.hpp"

namespace ab {

// Sum of the straight-line distances between consecutive positions; 0 for fewer than 2.
double pathLength(std::span<const Pose2> poses);
double pathLength(std::span<const Eigen::Vector2d> points);

// dist[k] = length of poses[0..k]; dist[0] = 0, same size as `poses` (empty for empty input).
std::vector<double> cumulativeDistance(std::span<const Pose2> poses);

}  // namespace ab
