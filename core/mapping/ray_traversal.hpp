// The cells a line segment crosses, in order, exactly (Amanatides & Woo 1987): every cell whose
// square the segment's interior passes through, and no other. cv::LineIterator's Bresenham lines
// round to cell indices instead and, on beams grazing a wall, mark cells inside the wall as
// crossed; the occupancy grid needs the exact set.
#pragma once

#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/geom/grid_map.hpp"

namespace ab {

// Calls visit(ix, iy) for each cell from the one holding (x0, y0) to the one holding (x1, y1),
// including both; cells may lie outside the grid (the caller skips them). When the segment passes
// exactly through a cell corner it steps in x first.
template <class Visit>
void traverseCells(const GridGeometry& g, double x0, double y0, double x1, double y1, Visit visit) {
  int ix = g.cellX(x0), iy = g.cellY(y0);
  const int ex = g.cellX(x1), ey = g.cellY(y1);
  const double dx = x1 - x0, dy = y1 - y0;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Segment parameter t in [0, 1] at the next x and y cell boundary, and per cell.
  const double next_x = g.origin_x_m + (ix + (sx > 0 ? 1 : 0)) * g.resolution_m;
  const double next_y = g.origin_y_m + (iy + (sy > 0 ? 1 : 0)) * g.resolution_m;
  double t_x = dx != 0 ? (next_x - x0) / dx : inf;
  double t_y = dy != 0 ? (next_y - y0) / dy : inf;
  const double step_x = dx != 0 ? g.resolution_m / std::abs(dx) : inf;
  const double step_y = dy != 0 ? g.resolution_m / std::abs(dy) : inf;
  // The cell count bounds the loop even when rounding disagrees with cellX/cellY at the end.
  for (int n = std::abs(ex - ix) + std::abs(ey - iy); n > 0; --n) {
    visit(ix, iy);
    if (t_x <= t_y) {
      ix += sx;
      t_x += step_x;
    } else {
      iy += sy;
      t_y += step_y;
    }
  }
  visit(ex, ey);
}

}  // namespace ab
