// The pre-grasp pose beside a shelf front; see pregrasp.hpp.
#include "robot/stack/pregrasp.hpp"

#include <cmath>

namespace ab {
namespace {

// The unit's axes in the world.
Eigen::Vector2d axisX(const ShelfUnit& u) { return {std::cos(u.yaw_rad), std::sin(u.yaw_rad)}; }
Eigen::Vector2d axisY(const ShelfUnit& u) { return {-std::sin(u.yaw_rad), std::cos(u.yaw_rad)}; }

}  // namespace

const ShelfUnit* shelfUnitAt(const StorePlan& plan, double x_m, double y_m) {
  for (const ShelfUnit& u : plan.shelves) {
    const Eigen::Vector2d d(x_m - u.center_m[0], y_m - u.center_m[1]);
    if (std::abs(d.dot(axisX(u))) <= 0.5 * u.size_m[0] &&
        std::abs(d.dot(axisY(u))) <= 0.5 * u.size_m[1])
      return &u;
  }
  return nullptr;
}

ShelfFront shelfFront(const ShelfUnit& unit, const Eigen::Vector2d& block_m) {
  ShelfFront f;
  f.normal = {std::cos(unit.front_yaw_rad), std::sin(unit.front_yaw_rad)};
  // Half the footprint's extent along the normal: the front face's distance from the centre.
  const double extent = 0.5 * (std::abs(f.normal.dot(axisX(unit))) * unit.size_m[0] +
                               std::abs(f.normal.dot(axisY(unit))) * unit.size_m[1]);
  const Eigen::Vector2d c(unit.center_m[0], unit.center_m[1]);
  f.depth_m = extent - (block_m - c).dot(f.normal);
  return f;
}

std::optional<Pose2> shelfPregraspPose(const Eigen::Vector2d& block_m, const ShelfUnit& unit,
                                       const AutonomyParams& params,
                                       const std::function<bool(const Eigen::Vector2d&)>& valid) {
  const ShelfFront f = shelfFront(unit, block_m);
  const Eigen::Vector2d heading(-f.normal.y(), f.normal.x());
  const double yaw = std::atan2(heading.y(), heading.x());
  const Eigen::Vector2d beside = block_m + f.normal * (f.depth_m + params.front_clearance_m);
  for (double shift : {0.0, -0.05, 0.05, -0.1, 0.1, -0.15, 0.15, -0.2, 0.2}) {
    const Eigen::Vector2d p = beside - heading * (params.block_ahead_m + shift);
    if (valid(p)) return Pose2{p.x(), p.y(), yaw};
  }
  return std::nullopt;
}

std::optional<Eigen::Vector2d> shelfApproachPoint(
    const Pose2& pose, const Eigen::Vector2d& from, double approach_m,
    const std::function<bool(const Eigen::Vector2d&)>& valid) {
  if (approach_m <= 0.0) return std::nullopt;
  const Eigen::Vector2d at(pose.x_m, pose.y_m);
  const Eigen::Vector2d heading(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
  const Eigen::Vector2d d = from - at;
  const double along = d.dot(heading);
  const double lateral = d.x() * heading.y() - d.y() * heading.x();
  constexpr double kOnLineM = 0.1;
  // On the line already, behind the pose or a little past it (a new attempt's pose shifted
  // along the front): the way there is along the front as it is.
  if (std::abs(lateral) < kOnLineM && along < 1.5 * kOnLineM && along >= -approach_m - kOnLineM)
    return std::nullopt;
  // The segment is checked at the plan's resolution or finer.
  constexpr double kStepM = 0.025;
  for (double length_m : {approach_m, 0.5 * approach_m}) {
    const Eigen::Vector2d a = at - length_m * heading;
    const int n = static_cast<int>(std::ceil(length_m / kStepM));
    bool free = true;
    for (int i = 0; i <= n && free; ++i) free = valid(a + (at - a) * (static_cast<double>(i) / n));
    if (free) return a;
  }
  return std::nullopt;
}

}  // namespace ab
