// The pre-grasp pose beside a shelf front; see pregrasp.hpp.
#include "core/stack/pregrasp.hpp"

#include <cmath>

namespace ab {
namespace {

// The unit's axes in the world.
Eigen::Vector2d axisX(const ShelfUnit& u) { return {std::cos(u.yaw_rad), std::sin(u.yaw_rad)}; }
Eigen::Vector2d axisY(const ShelfUnit& u) { return {-std::sin(u.yaw_rad), std::cos(u.yaw_rad)}; }

}  // namespace

const ShelfUnit* shelfUnitAt(const World& plan, double x_m, double y_m) {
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

}  // namespace ab
