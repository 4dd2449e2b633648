// Final drift: where the odometry thinks the robot ended versus where it truly is, both in the
// world frame (odometry mapped through the true start pose, no alignment).
#pragma once

#include <span>

#include "robot/geom/pose2.hpp"

namespace ab {

struct Drift {
  double distance_m = 0.0;   // ‖truth position − estimate position‖
  double heading_rad = 0.0;  // wrapAngle(truth yaw − estimate yaw), in (−π, π]; signed
};

// Drift between two poses given in the same frame.
Drift finalDrift(const Pose2& truth, const Pose2& estimate);

// Drift between the last poses of two trajectories. If either is empty both fields are NaN
// (not measured); the trajectories need not have equal length.
Drift finalDrift(std::span<const Pose2> truth, std::span<const Pose2> estimate);

// Maps a pose of the odometry frame (origin = robot start) into the world, given the true
// start pose; this is how odometry is compared with ground truth for drift.
inline Pose2 odometryToWorld(const Pose2& true_start, const Pose2& odom) {
  return true_start.compose(odom);
}

}  // namespace ab
