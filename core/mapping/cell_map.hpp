// A map with three cell states (free, occupied, unknown): what the built map knows, and what
// frontier search and exploration read. Hand-made ones make exact tests.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geom/grid_map.hpp"

namespace ab {

enum class Cell : std::uint8_t { Free = 0, Occupied = 1, Unknown = 2 };

struct CellMap {
  GridGeometry geometry;
  std::vector<Cell> cells;  // geometry.cells() entries, row-major

  Cell at(int ix, int iy) const {
    return geometry.contains(ix, iy) ? cells[geometry.index(ix, iy)] : Cell::Occupied;
  }
};

// The two binary views planning can use. Unknown = obstacle is the safe view for plans that
// must stay in space the robot has seen; unknown = free is the optimistic view for driving
// towards frontiers while exploring (plans are redone as the map grows).
BinaryGrid unknownAsObstacle(const CellMap& map);
BinaryGrid unknownAsFree(const CellMap& map);
// 1 where the cell is not Unknown.
std::vector<std::uint8_t> observedMask(const CellMap& map);

}  // namespace ab
