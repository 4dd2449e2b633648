// A regular grid over the floor and a binary occupancy raster on it: the common currency of
// mapping (which builds them), planning (which inflates and searches them) and scoring.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ab {

// Cell (ix, iy) covers [origin_x_m + ix*resolution_m, +resolution_m) in x, likewise in y.
// Cells are stored row-major: index = iy * width + ix.
struct GridGeometry {
  double origin_x_m = 0.0;  // world coordinates of the lower-left corner of cell (0, 0)
  double origin_y_m = 0.0;
  double resolution_m = 0.05;
  int width = 0;
  int height = 0;

  std::size_t cells() const { return static_cast<std::size_t>(width) * height; }
  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  std::size_t index(int ix, int iy) const { return static_cast<std::size_t>(iy) * width + ix; }
  int cellX(double x_m) const { return static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m)); }
  int cellY(double y_m) const { return static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m)); }
  double centerX(int ix) const { return origin_x_m + (ix + 0.5) * resolution_m; }
  double centerY(int iy) const { return origin_y_m + (iy + 0.5) * resolution_m; }
};

// 1 = obstacle, 0 = free. Cells outside the grid count as obstacles.
struct BinaryGrid {
  GridGeometry geometry;
  std::vector<std::uint8_t> occupied;  // geometry.cells() entries

  bool blocked(int ix, int iy) const {
    return !geometry.contains(ix, iy) || occupied[geometry.index(ix, iy)] != 0;
  }
};

}  // namespace ab
