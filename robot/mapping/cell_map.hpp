// The binary views planning takes of a three-state map (robot/geom/cell_map.hpp). Hand-made maps
// make exact tests.
#pragma once

#include <cstdint>
#include <vector>

#include "robot/geom/cell_map.hpp"
#include "robot/geom/grid_map.hpp"

namespace ab {

// The two binary views planning can use. Unknown = obstacle is the safe view for plans that
// must stay in space the robot has seen; unknown = free is the optimistic view for driving
// towards frontiers while exploring (plans are redone as the map grows).
BinaryGrid unknownAsObstacle(const CellMap& map);
BinaryGrid unknownAsFree(const CellMap& map);
// 1 where the cell is not Unknown.
std::vector<std::uint8_t> observedMask(const CellMap& map);

}  // namespace ab
