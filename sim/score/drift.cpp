// Final drift; see drift.hpp.
#include "sim/score/drift.hpp"

#include <cmath>
#include <limits>

namespace ab {

Drift finalDrift(const Pose2& truth, const Pose2& estimate) {
  return {std::hypot(truth.x_m - estimate.x_m, truth.y_m - estimate.y_m),
          wrapAngle(truth.yaw_rad - estimate.yaw_rad)};
}

Drift finalDrift(std::span<const Pose2> truth, std::span<const Pose2> estimate) {
  if (truth.empty() || estimate.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  return finalDrift(truth.back(), estimate.back());
}

}  // namespace ab
