// Rasterisation of the scenario's boxes and the reachable free space; see true_map.hpp.
#include "robot/mapping/true_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ab {
namespace {

// Overlaps below this area-free tolerance are edges that merely touch (a wall face lying on a
// cell boundary computed as origin + k * resolution with rounding error).
constexpr double kTouch_m = 1e-9;

struct Rect {
  Vec2 center_m;
  Vec2 half_m;
  double yaw_rad;
};

// Separating-axis test between an axis-aligned cell and a rotated rectangle: they overlap in
// area iff their projections overlap by more than kTouch_m on all four candidate axes.
bool overlaps(const Rect& r, double x0, double y0, double x1, double y1) {
  const double c = std::cos(r.yaw_rad), s = std::sin(r.yaw_rad);
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const double hx = 0.5 * (x1 - x0), hy = 0.5 * (y1 - y0);
  const double dx = r.center_m[0] - cx, dy = r.center_m[1] - cy;
  // Rectangle's extent along world x and y.
  const double ex = std::abs(c) * r.half_m[0] + std::abs(s) * r.half_m[1];
  const double ey = std::abs(s) * r.half_m[0] + std::abs(c) * r.half_m[1];
  if (std::abs(dx) >= hx + ex - kTouch_m || std::abs(dy) >= hy + ey - kTouch_m) return false;
  // The cell's extent along the rectangle's own axes.
  const double du = c * dx + s * dy, dv = -s * dx + c * dy;
  const double eu = std::abs(c) * hx + std::abs(s) * hy;
  const double ev = std::abs(s) * hx + std::abs(c) * hy;
  return std::abs(du) < r.half_m[0] + eu - kTouch_m && std::abs(dv) < r.half_m[1] + ev - kTouch_m;
}

void paint(const Rect& r, BinaryGrid& grid) {
  const GridGeometry& g = grid.geometry;
  const double c = std::abs(std::cos(r.yaw_rad)), s = std::abs(std::sin(r.yaw_rad));
  const double ex = c * r.half_m[0] + s * r.half_m[1], ey = s * r.half_m[0] + c * r.half_m[1];
  const int ix0 = std::max(0, g.cellX(r.center_m[0] - ex) - 1);
  const int ix1 = std::min(g.width - 1, g.cellX(r.center_m[0] + ex) + 1);
  const int iy0 = std::max(0, g.cellY(r.center_m[1] - ey) - 1);
  const int iy1 = std::min(g.height - 1, g.cellY(r.center_m[1] + ey) + 1);
  for (int iy = iy0; iy <= iy1; ++iy) {
    const double y0 = g.origin_y_m + iy * g.resolution_m;
    for (int ix = ix0; ix <= ix1; ++ix) {
      const double x0 = g.origin_x_m + ix * g.resolution_m;
      if (overlaps(r, x0, y0, x0 + g.resolution_m, y0 + g.resolution_m))
        grid.occupied[g.index(ix, iy)] = 1;
    }
  }
}

}  // namespace

GridGeometry floorGeometry(const StorePlan& world, double resolution_m) {
  GridGeometry g;
  g.resolution_m = resolution_m;
  g.origin_x_m = world.floor_center_m[0] - 0.5 * world.floor_size_m[0];
  g.origin_y_m = world.floor_center_m[1] - 0.5 * world.floor_size_m[1];
  // The small tolerance keeps 16.1 / 0.05 = 322.00000000000006 from growing a sliver column.
  g.width = static_cast<int>(std::ceil(world.floor_size_m[0] / resolution_m - 1e-9));
  g.height = static_cast<int>(std::ceil(world.floor_size_m[1] / resolution_m - 1e-9));
  return g;
}

BinaryGrid rasterizeWorld(const StorePlan& world, const GridGeometry& geometry) {
  BinaryGrid grid;
  grid.geometry = geometry;
  grid.occupied.assign(geometry.cells(), 0);
  auto half = [](const Vec2& size) { return Vec2{0.5 * size[0], 0.5 * size[1]}; };
  for (const BoxObstacle& b : world.walls) paint({b.center_m, half(b.size_m), b.yaw_rad}, grid);
  for (const BoxObstacle& b : world.tables) paint({b.center_m, half(b.size_m), b.yaw_rad}, grid);
  for (const ShelfUnit& u : world.shelves) paint({u.center_m, half(u.size_m), u.yaw_rad}, grid);
  return grid;
}

std::vector<std::uint8_t> reachableFree(const BinaryGrid& truth, double x_m, double y_m) {
  const GridGeometry& g = truth.geometry;
  std::vector<std::uint8_t> region(g.cells(), 0);
  const int sx = g.cellX(x_m), sy = g.cellY(y_m);
  if (truth.blocked(sx, sy)) return region;
  // Free = 255, obstacle = 0; floodFill paints the 4-connected free component with 1.
  cv::Mat img(g.height, g.width, CV_8U);
  for (std::size_t i = 0; i < g.cells(); ++i) img.data[i] = truth.occupied[i] ? 0 : 255;
  cv::floodFill(img, cv::Point(sx, sy), cv::Scalar(1), nullptr, cv::Scalar(0), cv::Scalar(0), 4);
  for (std::size_t i = 0; i < g.cells(); ++i) region[i] = img.data[i] == 1 ? 1 : 0;
  return region;
}

}  // namespace ab
