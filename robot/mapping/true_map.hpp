// The ground-truth map: the scenario's walls, shelf units and tables rasterised onto the same
// grid the robot builds, for scoring the built map and for planner-only studies.
#pragma once

#include <cstdint>
#include <vector>

#include "robot/api/store_plan.hpp"
#include "robot/geom/grid_map.hpp"

namespace ab {

// The grid over the world's floor: origin at the floor's lower-left corner, ceil(size / res)
// cells per axis.
GridGeometry floorGeometry(const StorePlan& world, double resolution_m);

// Cell rule: a cell is an obstacle when its square overlaps the interior of any box (walls,
// shelf units, tables) by a positive area; touching along an edge does not count. With this
// rule the free cells lie wholly in true free space, so a path that is collision-free on the
// grid inflated by the footprint radius is collision-free in the exact configuration space, and
// the visibility-graph optimum on the true boxes is a lower bound for it (path_ratio >= 1).
BinaryGrid rasterizeWorld(const StorePlan& world, const GridGeometry& geometry);

// The free cells 4-connected to the cell at (x_m, y_m) in `truth`: the store's interior, the
// true free space that exploration can reach (strips of floor outside the walls excluded).
// Empty mask (all 0) when that cell is an obstacle.
std::vector<std::uint8_t> reachableFree(const BinaryGrid& truth, double x_m, double y_m);

}  // namespace ab
