// A map with three cell states (free, occupied, unknown): what a built map knows, and what
// frontier search, exploration and a localiser on the built map read. Plain data, so it crosses
// the robot API (robot/api/localizer.hpp); the views on it are in robot/mapping/cell_map.hpp.
#pragma once

#include <cstdint>
#include <vector>

#include "robot/geom/grid_map.hpp"

namespace ab {

enum class Cell : std::uint8_t { Free = 0, Occupied = 1, Unknown = 2 };

struct CellMap {
  GridGeometry geometry;
  std::vector<Cell> cells;  // geometry.cells() entries, row-major

  Cell at(int ix, int iy) const {
    return geometry.contains(ix, iy) ? cells[geometry.index(ix, iy)] : Cell::Occupied;
  }
};

}  // namespace ab
