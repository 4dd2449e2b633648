// The store's solids an arm motion must clear, as the robot believes them: the store plan's
// boards, panels, tables and walls within the arm's reach of a base pose, in that pose's
// base_link frame (GraspRequest::obstacles_base).
#pragma once

#include <vector>

#include "robot/arm/arm_collision.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

// The solids of `world_solids` (world frame) whose bounds come within `reach_m` horizontally
// (and 1 m below, 2.5 m above) of base_link at `base`, `base_height_m` above the floor,
// re-expressed in base_link and grown by `margin_m` horizontally (room for the error of the
// believed pose, which is planar; a board's top stays at its height, where a finger passes
// 1.5 cm above it at a grasp).
std::vector<SolidBox> solidsNearBase(const std::vector<SolidBox>& world_solids, const Pose2& base,
                                     double base_height_m, double reach_m, double margin_m);

}  // namespace ab
