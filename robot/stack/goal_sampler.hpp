// Goals for planner-only studies: points drawn uniformly over the free configuration space that
// is connected to the start, each at least a given straight-line distance from the one before.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/geom/grid_map.hpp"

namespace ab {

// `count` goals in `cspace` (the inflated grid): goal k is at least `min_distance_m` from goal
// k - 1 (goal 0 from `start_m`, which must be valid), uniform over the area of the free cells
// 4-connected to the start's cell, so every goal is reachable. The same seed gives the same
// goals. Throws std::runtime_error when the start is blocked or no goal that far is found.
std::vector<Eigen::Vector2d> sampleGoalChain(const BinaryGrid& cspace,
                                             const Eigen::Vector2d& start_m, int count,
                                             double min_distance_m, std::uint64_t seed);

// Draws per goal before sampleGoalChain gives up on the distance.
inline constexpr int kMaxGoalDraws = 10000;

}  // namespace ab
