// Dijkstra on an 8-connected grid; see grid_search.hpp.
#include "robot/mapping/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace ab {

PathField gridDijkstra(const BinaryGrid& blocked, int sx, int sy) {
  PathField f;
  GridDijkstra().run(blocked, sx, sy, f);
  return f;
}

void GridDijkstra::Fifo::push(const Open& e) {
  // Drop the consumed front once it is most of the buffer: amortised O(1), and the buffer stays
  // near the size of the search's wavefront.
  if (head >= 4096 && 2 * head >= items.size()) {
    items.erase(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(head));
    head = 0;
  }
  items.push_back(e);
}

void GridDijkstra::Fifo::take(double d, std::vector<Open>& out) {
  for (; head < items.size() && items[head].d == d; ++head) out.push_back(items[head]);
}

// Dijkstra's order is (distance, index): entries pop by least distance, ties by lower cell index
// (the source of the parents' determinism). With only two step lengths a heap is not needed
// (Dial's idea for few distinct edge costs): cells are expanded in nondecreasing distance and
// rounded addition is monotonic, so the entries each step length pushes arrive in nondecreasing
// distance, and two FIFOs hold them sorted. The least entries are at their fronts; the entries
// tied at that distance are sorted by index. Expanding them pushes only larger distances, so the
// pop order, and hence every distance and parent, is the binary heap's.
void GridDijkstra::run(const BinaryGrid& blocked, int sx, int sy, PathField& f) {
  search(blocked, sx, sy, nullptr, f);
}

double GridDijkstra::runToNearest(const BinaryGrid& blocked, int sx, int sy,
                                  const std::vector<std::uint8_t>& target, PathField& f) {
  return search(blocked, sx, sy, target.data(), f);
}

void GridDijkstra::pad(const BinaryGrid& blocked) {
  const GridGeometry& g = blocked.geometry;
  const std::ptrdiff_t w = g.width, pw = w + 2;
  padded_.assign(static_cast<std::size_t>(pw) * (g.height + 2), 1);
  for (int iy = 0; iy < g.height; ++iy) {
    const std::uint8_t* row = blocked.occupied.data() + iy * w;
    std::uint8_t* out = padded_.data() + (iy + 1) * pw + 1;
    for (std::ptrdiff_t ix = 0; ix < w; ++ix) out[ix] = row[ix] != 0 ? 1 : 0;
  }
}

void GridDijkstra::reach(const BinaryGrid& blocked, int sx, int sy,
                         std::vector<std::uint8_t>& out) {
  const GridGeometry& g = blocked.geometry;
  out.assign(g.cells(), 0);
  if (!g.contains(sx, sy)) return;
  pad(blocked);
  const std::ptrdiff_t w = g.width, pw = w + 2;
  const auto s = static_cast<std::uint32_t>(g.index(sx, sy));
  out[s] = 1;  // the source counts as reached even when it is blocked, as for run()
  flood_.clear();
  flood_.push_back({s, static_cast<std::uint32_t>((sy + 1) * pw + sx + 1)});
  while (!flood_.empty()) {
    const Cell top = flood_.back();
    flood_.pop_back();
    const std::uint8_t* b = padded_.data() + top.pi;
    const auto visit = [&](std::ptrdiff_t dj, std::ptrdiff_t dpj) {
      const std::size_t j = top.i + dj;
      if (out[j]) return;
      out[j] = 1;
      flood_.push_back({static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(top.pi + dpj)});
    };
    // run()'s moves: a diagonal step needs its two side cells free.
    const bool down = !b[-pw], up = !b[pw], left = !b[-1], right = !b[1];
    if (down && left && !b[-pw - 1]) visit(-w - 1, -pw - 1);
    if (down) visit(-w, -pw);
    if (down && right && !b[-pw + 1]) visit(-w + 1, -pw + 1);
    if (left) visit(-1, -1);
    if (right) visit(1, 1);
    if (up && left && !b[pw - 1]) visit(w - 1, pw - 1);
    if (up) visit(w, pw);
    if (up && right && !b[pw + 1]) visit(w + 1, pw + 1);
  }
}

double GridDijkstra::search(const BinaryGrid& blocked, int sx, int sy, const std::uint8_t* target,
                            PathField& f) {
  const GridGeometry& g = blocked.geometry;
  f.geometry = g;
  f.distance_m.assign(g.cells(), std::numeric_limits<double>::infinity());
  f.parent.assign(g.cells(), -1);
  double nearest = std::numeric_limits<double>::infinity();
  if (!g.contains(sx, sy)) return nearest;
  const std::ptrdiff_t w = g.width, pw = w + 2;
  pad(blocked);
  straight_.items.clear();
  straight_.head = 0;
  diagonal_.items.clear();
  diagonal_.head = 0;
  double* dist = f.distance_m.data();
  std::int32_t* parent = f.parent.data();
  const auto s = static_cast<std::uint32_t>(g.index(sx, sy));
  dist[s] = 0.0;
  straight_.push({0.0, s, static_cast<std::uint32_t>((sy + 1) * pw + sx + 1)});
  const double straight = g.resolution_m, diagonal = std::sqrt(2.0) * g.resolution_m;
  while (!straight_.empty() || !diagonal_.empty()) {
    const double d = straight_.empty()   ? diagonal_.items[diagonal_.head].d
                     : diagonal_.empty() ? straight_.items[straight_.head].d
                                         : std::min(straight_.items[straight_.head].d,
                                                    diagonal_.items[diagonal_.head].d);
    // Every target at the nearest target's distance is settled: the rest are farther.
    if (d > nearest) break;
    ties_.clear();
    straight_.take(d, ties_);
    diagonal_.take(d, ties_);
    if (ties_.size() > 1)  // indices are unique among them: a push needs a strictly less d
      std::sort(ties_.begin(), ties_.end(), [](const Open& a, const Open& b) { return a.i < b.i; });
    for (const Open& top : ties_) {
      if (d > dist[top.i]) continue;  // a stale entry: the cell was reached shorter since
      if (target && target[top.i]) nearest = d;
      const std::uint8_t* b = padded_.data() + top.pi;
      const auto relax = [&](std::ptrdiff_t dj, std::ptrdiff_t dpj, bool diag) {
        const std::size_t j = top.i + dj;
        const double nd = d + (diag ? diagonal : straight);
        if (nd < dist[j]) {
          dist[j] = nd;
          parent[j] = static_cast<std::int32_t>(top.i);
          (diag ? diagonal_ : straight_)
              .push({nd, static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(top.pi + dpj)});
        }
      };
      // The 3 x 3 neighbourhood row by row; a diagonal step needs its two side cells free too.
      const bool down = !b[-pw], up = !b[pw], left = !b[-1], right = !b[1];
      if (down && left && !b[-pw - 1]) relax(-w - 1, -pw - 1, true);
      if (down) relax(-w, -pw, false);
      if (down && right && !b[-pw + 1]) relax(-w + 1, -pw + 1, true);
      if (left) relax(-1, -1, false);
      if (right) relax(1, 1, false);
      if (up && left && !b[pw - 1]) relax(w - 1, pw - 1, true);
      if (up) relax(w, pw, false);
      if (up && right && !b[pw + 1]) relax(w + 1, pw + 1, true);
    }
  }
  return nearest;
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
