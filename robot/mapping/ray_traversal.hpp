// The cells a line segment crosses, in order, exactly (Amanatides & Woo 1987): every cell whose
// square the segment's interior passes through, and no other. cv::LineIterator's Bresenham lines
// round to cell indices instead and, on beams grazing a wall, mark cells inside the wall as
// crossed; the occupancy grid needs the exact set.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>

#include "robot/geom/grid_map.hpp"

namespace ab {

// The walk's state: the current cell, the end cell, and the segment parameter t in [0, 1] at the
// next x and y cell boundary with its increment per cell. Both traversals below step it alike,
// so they visit the same cells.
struct CellWalk {
  int ix, iy, ex, ey, sx, sy;
  double t_x, t_y, step_x, step_y;

  CellWalk(const GridGeometry& g, double x0, double y0, double x1, double y1)
      : ix(g.cellX(x0)), iy(g.cellY(y0)), ex(g.cellX(x1)), ey(g.cellY(y1)) {
    const double dx = x1 - x0, dy = y1 - y0;
    sx = dx > 0 ? 1 : -1;
    sy = dy > 0 ? 1 : -1;
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double next_x = g.origin_x_m + (ix + (sx > 0 ? 1 : 0)) * g.resolution_m;
    const double next_y = g.origin_y_m + (iy + (sy > 0 ? 1 : 0)) * g.resolution_m;
    t_x = dx != 0 ? (next_x - x0) / dx : inf;
    t_y = dy != 0 ? (next_y - y0) / dy : inf;
    step_x = dx != 0 ? g.resolution_m / std::abs(dx) : inf;
    step_y = dy != 0 ? g.resolution_m / std::abs(dy) : inf;
  }
  // The cell count bounds the loop even when rounding disagrees with cellX/cellY at the end.
  int steps() const { return std::abs(ex - ix) + std::abs(ey - iy); }
  // On to the next cell; true when the step was in x (at a cell corner x goes first).
  bool step() {
    if (t_x <= t_y) {
      ix += sx;
      t_x += step_x;
      return true;
    }
    iy += sy;
    t_y += step_y;
    return false;
  }
};

// Calls visit(ix, iy) for each cell from the one holding (x0, y0) to the one holding (x1, y1),
// including both; cells may lie outside the grid (the caller skips them). When the segment passes
// exactly through a cell corner it steps in x first. In rare rounding cases the walk reaches the
// end cell before its last step; the end cell is visited last in any case.
template <class Visit>
void traverseCells(const GridGeometry& g, double x0, double y0, double x1, double y1, Visit visit) {
  CellWalk w(g, x0, y0, x1, y1);
  for (int n = w.steps(); n > 0; --n) {
    visit(w.ix, w.iy);
    w.step();
  }
  visit(w.ex, w.ey);
}

// The same walk restricted to the grid: calls visit(i) with the row-major index of each cell of
// traverseCells(...) that lies on the grid, in the same order (the end cell's last visit too).
// Faster for long beams: it steps the linear index, and since a walk's ix and iy are monotonic a
// walk that has left the rectangle never re-enters it, so it stops there.
template <class Visit>
void traverseGridCells(const GridGeometry& g, double x0, double y0, double x1, double y1,
                       Visit visit) {
  CellWalk w(g, x0, y0, x1, y1);
  int n = w.steps();
  // Walk outside the grid cell by cell until the first cell on it (or the end).
  for (; n > 0 && !g.contains(w.ix, w.iy); --n) w.step();
  if (n > 0) {
    // On the grid now: the walk leaves it when ix or iy reaches these. (A branchless step, by
    // masks or by indexing x/y arrays, measured 4-8 times slower: it puts the compare on the
    // loop's dependency chain, while the predicted branch lets cells overlap.)
    const int x_out = w.sx > 0 ? g.width : -1, y_out = w.sy > 0 ? g.height : -1;
    const std::ptrdiff_t di = w.sx, dj = w.sy > 0 ? g.width : -g.width;
    std::ptrdiff_t i = static_cast<std::ptrdiff_t>(g.index(w.ix, w.iy));
    for (; n > 0; --n) {
      visit(static_cast<std::size_t>(i));
      if (w.step()) {
        i += di;
        if (w.ix == x_out) break;
      } else {
        i += dj;
        if (w.iy == y_out) break;
      }
    }
  }
  if (g.contains(w.ex, w.ey)) visit(g.index(w.ex, w.ey));
}

}  // namespace ab
