// Trajectory length; see trajectory_length.hpp.
#include "sim/score/trajectory_length.hpp"

#include <cmath>

namespace ab {

double pathLength(std::span<const Pose2> poses) {
  double length_m = 0.0;
  for (std::size_t k = 1; k < poses.size(); ++k)
    length_m += std::hypot(poses[k].x_m - poses[k - 1].x_m, poses[k].y_m - poses[k - 1].y_m);
  return length_m;
}

double pathLength(std::span<const Eigen::Vector2d> points) {
  double length_m = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) length_m += (points[k] - points[k - 1]).norm();
  return length_m;
}

std::vector<double> cumulativeDistance(std::span<const Pose2> poses) {
  std::vector<double> dist_m(poses.size(), 0.0);
  for (std::size_t k = 1; k < poses.size(); ++k)
    dist_m[k] = dist_m[k - 1] +
                std::hypot(poses[k].x_m - poses[k - 1].x_m, poses[k].y_m - poses[k - 1].y_m);
  return dist_m;
}

}  // namespace ab
