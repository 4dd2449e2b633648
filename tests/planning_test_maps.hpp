// Hand-made grids for the planning tests: a wall with a one-cell gap, a U-trap and two shelves.
#pragma once

#include <initializer_list>
#include <utility>

#include "robot/geom/grid_map.hpp"

namespace ab::test {

inline BinaryGrid emptyGrid(int width, int height, double resolution_m) {
  BinaryGrid g;
  g.geometry = {0.0, 0.0, resolution_m, width, height};
  g.occupied.assign(g.geometry.cells(), 0);
  return g;
}

inline void fill(BinaryGrid& g, int x0, int y0, int x1, int y1) {  // inclusive cell range
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) g.occupied[g.geometry.index(x, y)] = 1;
}

// 20 x 11 cells of 1 m; wall in column 10 with its only gap at cell (10, 5).
inline BinaryGrid wallWithGap() {
  BinaryGrid g = emptyGrid(20, 11, 1.0);
  fill(g, 10, 0, 10, 4);
  fill(g, 10, 6, 10, 10);
  return g;
}

// 20 x 20 cells of 0.5 m; a U open upwards: bar y = 6 (x 6..13), arms x = 6 and x = 13 (y 6..13).
inline BinaryGrid uTrap() {
  BinaryGrid g = emptyGrid(20, 20, 0.5);
  fill(g, 6, 6, 13, 6);
  fill(g, 6, 6, 6, 13);
  fill(g, 13, 6, 13, 13);
  return g;
}

// 10 m x 6 m at 0.1 m: two shelf blocks with aisles around them, for the OMPL planners.
inline BinaryGrid twoShelves() {
  BinaryGrid g = emptyGrid(100, 60, 0.1);
  fill(g, 20, 15, 79, 24);  // shelf 1: x 2..8 m, y 1.5..2.5 m
  fill(g, 20, 35, 79, 44);  // shelf 2: x 2..8 m, y 3.5..4.5 m
  return g;
}

}  // namespace ab::test
