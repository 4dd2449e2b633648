// Planar pose (x, y, yaw) and the few operations every module needs on it.
#pragma once

#include <cmath>
#include <numbers>

namespace ab {

// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a_rad) {
  a_rad = std::remainder(a_rad, 2.0 * std::numbers::pi);
  return a_rad <= -std::numbers::pi ? a_rad + 2.0 * std::numbers::pi : a_rad;
}

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  // this ∘ other: `other` expressed in this pose's frame, mapped to the parent frame.
  Pose2 compose(const Pose2& other) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {x_m + c * other.x_m - s * other.y_m, y_m + s * other.x_m + c * other.y_m,
            wrapAngle(yaw_rad + other.yaw_rad)};
  }
  Pose2 inverse() const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {-(c * x_m + s * y_m), -(-s * x_m + c * y_m), wrapAngle(-yaw_rad)};
  }
  // this⁻¹ ∘ other: `other` seen from this pose.
  Pose2 between(const Pose2& other) const { return inverse().compose(other); }
};

// A pose with the simulated time it holds at.
struct StampedPose2 {
  double t_s = 0.0;
  Pose2 pose;
};

}  // namespace ab
