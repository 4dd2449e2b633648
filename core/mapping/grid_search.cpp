// Dijkstra on an 8-connected grid; see grid_search.hpp.
#include "core/mapping/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace ab {

bool PathField::reachable(std::size_t i) const { return std::isfinite(distance_m[i]); }

PathField gridDijkstra(const BinaryGrid& blocked, int sx, int sy) {
  const GridGeometry& g = blocked.geometry;
  PathField f;
  f.geometry = g;
  f.distance_m.assign(g.cells(), std::numeric_limits<double>::infinity());
  f.parent.assign(g.cells(), -1);
  if (!g.contains(sx, sy)) return f;
  using Entry = std::pair<double, std::size_t>;  // (distance, index): ties by index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::size_t s = g.index(sx, sy);
  f.distance_m[s] = 0.0;
  open.push({0.0, s});
  const double straight = g.resolution_m, diagonal = std::sqrt(2.0) * g.resolution_m;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > f.distance_m[i]) continue;
    const int ix = static_cast<int>(i % g.width), iy = static_cast<int>(i / g.width);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || blocked.blocked(ix + dx, iy + dy)) continue;
        if (dx != 0 && dy != 0 && (blocked.blocked(ix + dx, iy) || blocked.blocked(ix, iy + dy)))
          continue;
        const std::size_t j = g.index(ix + dx, iy + dy);
        const double nd = d + (dx != 0 && dy != 0 ? diagonal : straight);
        if (nd < f.distance_m[j]) {
          f.distance_m[j] = nd;
          f.parent[j] = static_cast<std::int32_t>(i);
          open.push({nd, j});
        }
      }
    }
  }
  return f;
}

std::vector<Eigen::Vector2d> extractPath(const PathField& field, std::size_t goal) {
  std::vector<Eigen::Vector2d> path;
  if (goal >= field.distance_m.size() || !field.reachable(goal)) return path;
  const GridGeometry& g = field.geometry;
  for (std::int64_t i = static_cast<std::int64_t>(goal); i >= 0; i = field.parent[i]) {
    const int ix = static_cast<int>(i % g.width), iy = static_cast<int>(i / g.width);
    path.emplace_back(g.centerX(ix), g.centerY(iy));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::int64_t nearestFreeCell(const BinaryGrid& blocked, int ix, int iy, int max_cells) {
  std::int64_t best = -1;
  int best_d2 = std::numeric_limits<int>::max();
  for (int dy = -max_cells; dy <= max_cells; ++dy) {
    for (int dx = -max_cells; dx <= max_cells; ++dx) {
      const int d2 = dx * dx + dy * dy;
      if (d2 > max_cells * max_cells || blocked.blocked(ix + dx, iy + dy)) continue;
      const auto i = static_cast<std::int64_t>(blocked.geometry.index(ix + dx, iy + dy));
      if (d2 < best_d2 || (d2 == best_d2 && i < best)) {
        best = i;
        best_d2 = d2;
      }
    }
  }
  return best;
}

}  // namespace ab
