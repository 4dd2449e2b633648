// Where the base should stand to grasp a block it believes in: beside the block's shelf unit,
// facing along the unit's open front with the shelf on the robot's left, where the arm reaches
// (as at the reference project's grab stops, whose grasp points lie 0.7-0.8 m to the left of
// base_link).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>

#include "robot/api/mission_params.hpp"
#include "robot/api/store_plan.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

// The shelf unit of the store plan whose footprint holds (x, y), or nullptr.
const ShelfUnit* shelfUnitAt(const StorePlan& plan, double x_m, double y_m);

// The unit's front: the outward normal (front_yaw_rad) and the signed distance of the block
// behind the front face along it (positive inside the unit).
struct ShelfFront {
  Eigen::Vector2d normal;
  double depth_m = 0.0;
};
ShelfFront shelfFront(const ShelfUnit& unit, const Eigen::Vector2d& block_m);

// The pre-grasp pose: heading along the front (normal turned +90°, so the shelf is on the left),
// centre params.front_clearance_m out from the front face and params.block_ahead_m behind the
// block along the heading. When `valid` rejects that point, the block-ahead distance is varied
// by ±0.05 m steps up to ±0.2 m (a block near a shelf end or another obstacle); nullopt when
// none is valid.
std::optional<Pose2> shelfPregraspPose(const Eigen::Vector2d& block_m, const ShelfUnit& unit,
                                       const AutonomyParams& params,
                                       const std::function<bool(const Eigen::Vector2d&)>& valid);

// Where a leg to `pose` should arrive from so that its last segment runs along the shelf front
// in the pose's heading: the point `approach_m` behind the pose on its heading's line, when it
// and the segment to the pose are valid (halved once when not). Always behind, so that the
// base arrives facing the heading: a half turn at the pose itself, with the lagging wheel
// swinging the base sideways, can take it the 0.18 m into the shelf front. nullopt when
// approach_m is 0, when `from` (the base's position) is already on that line within 0.1 m,
// behind the pose (up to approach_m + 0.1 m) or at most 0.15 m past it, or when no valid
// approach point is found.
std::optional<Eigen::Vector2d> shelfApproachPoint(
    const Pose2& pose, const Eigen::Vector2d& from, double approach_m,
    const std::function<bool(const Eigen::Vector2d&)>& valid);

}  // namespace ab
