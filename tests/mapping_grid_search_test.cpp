// The grid Dijkstra's exact contract (pop order by distance then cell index, reusable buffers)
// and the grid-clipped cell walk of the occupancy grid: hand-worked cases, and agreement with
// the plain definitions (a binary-heap Dijkstra, the unclipped walk) on random grids.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "robot/mapping/grid_search.hpp"
#include "robot/mapping/occupancy_grid.hpp"
#include "robot/mapping/ray_traversal.hpp"
#include "robot/rng/rng.hpp"

namespace ab {
namespace {

GridGeometry geometry(int width, int height, double resolution_m) {
  GridGeometry g;
  g.width = width;
  g.height = height;
  g.resolution_m = resolution_m;
  return g;
}

BinaryGrid openGrid(int width, int height, double resolution_m) {
  const GridGeometry g = geometry(width, height, resolution_m);
  return {g, std::vector<std::uint8_t>(g.cells(), 0)};
}

// The definition: a binary heap of (distance, index), neighbours in row-major order, strict <.
PathField heapDijkstra(const BinaryGrid& blocked, int sx, int sy) {
  const GridGeometry& g = blocked.geometry;
  PathField f;
  f.geometry = g;
  f.distance_m.assign(g.cells(), std::numeric_limits<double>::infinity());
  f.parent.assign(g.cells(), -1);
  if (!g.contains(sx, sy)) return f;
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  f.distance_m[g.index(sx, sy)] = 0.0;
  open.push({0.0, g.index(sx, sy)});
  const double diagonal = std::sqrt(2.0) * g.resolution_m;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > f.distance_m[i]) continue;
    const int ix = static_cast<int>(i % g.width), iy = static_cast<int>(i / g.width);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || blocked.blocked(ix + dx, iy + dy)) continue;
        if (dx != 0 && dy != 0 && (blocked.blocked(ix + dx, iy) || blocked.blocked(ix, iy + dy)))
          continue;
        const std::size_t j = g.index(ix + dx, iy + dy);
        const double nd = d + (dx != 0 && dy != 0 ? diagonal : g.resolution_m);
        if (nd < f.distance_m[j]) {
          f.distance_m[j] = nd;
          f.parent[j] = static_cast<std::int32_t>(i);
          open.push({nd, j});
        }
      }
  }
  return f;
}

void expectSameField(const PathField& a, const PathField& b) {
  ASSERT_EQ(a.distance_m.size(), b.distance_m.size());
  // Bit for bit, not within a tolerance.
  EXPECT_EQ(std::memcmp(a.distance_m.data(), b.distance_m.data(), a.distance_m.size() * 8), 0);
  EXPECT_EQ(a.parent, b.parent);
}

TEST(MappingGridSearch, EqualDistancesPopByLowerCellIndex) {
  // 3 x 3, the centre blocked, source (0, 1): the paths over (0, 0)-(1, 0)-(2, 0) and
  // (0, 2)-(1, 2)-(2, 2) both reach (2, 1) at distance 4 (the diagonals would cut the centre).
  // (2, 0) = index 2 pops before (2, 2) = index 8, so it is the parent.
  BinaryGrid g = openGrid(3, 3, 1.0);
  g.occupied[g.geometry.index(1, 1)] = 1;
  const PathField f = gridDijkstra(g, 0, 1);
  EXPECT_EQ(f.distance_m[g.geometry.index(2, 1)], 4.0);
  EXPECT_EQ(f.parent[g.geometry.index(2, 1)], 2);
  EXPECT_EQ(f.parent[g.geometry.index(2, 0)], 1);
  EXPECT_EQ(f.parent[g.geometry.index(0, 1)], -1);
  EXPECT_FALSE(f.reachable(g.geometry.index(1, 1)));
}

TEST(MappingGridSearch, SourceOffTheGridReachesNothing) {
  const PathField f = gridDijkstra(openGrid(4, 3, 0.5), 4, 0);
  for (double d : f.distance_m) EXPECT_TRUE(std::isinf(d));
}

TEST(MappingGridSearch, MatchesTheBinaryHeapOnRandomGridsWithReusedBuffers) {
  Rng rng(2024);
  GridDijkstra search;  // one object across grids of changing size
  PathField reused;
  for (int t = 0; t < 60; ++t) {
    const int w = 2 + static_cast<int>(rng.below(50)), h = 2 + static_cast<int>(rng.below(40));
    // Resolution 1 makes many exactly equal sums, so ties are frequent.
    BinaryGrid g = openGrid(w, h, t % 2 == 0 ? 1.0 : 0.05);
    const double density = t % 5 == 0 ? 0.0 : 0.4 * rng.uniform01();
    for (auto& c : g.occupied) c = rng.uniform01() < density ? 1 : 0;
    const int sx = static_cast<int>(rng.below(w)), sy = static_cast<int>(rng.below(h));
    const PathField want = heapDijkstra(g, sx, sy);
    expectSameField(gridDijkstra(g, sx, sy), want);
    search.run(g, sx, sy, reused);
    expectSameField(reused, want);
  }
}

TEST(MappingGridSearch, ReachAndTheSearchToTheNearestTargetAgreeWithTheFullSearch) {
  Rng rng(77);
  GridDijkstra search;
  PathField full, part;
  std::vector<std::uint8_t> reached;
  for (int t = 0; t < 60; ++t) {
    const int w = 2 + static_cast<int>(rng.below(50)), h = 2 + static_cast<int>(rng.below(40));
    BinaryGrid g = openGrid(w, h, t % 2 == 0 ? 1.0 : 0.05);
    const double density = t % 5 == 0 ? 0.0 : 0.45 * rng.uniform01();
    for (auto& c : g.occupied) c = rng.uniform01() < density ? 1 : 0;
    const int sx = static_cast<int>(rng.below(w)), sy = static_cast<int>(rng.below(h));
    search.run(g, sx, sy, full);
    // Reachability: exactly the cells with a finite distance (the source too, blocked or not).
    search.reach(g, sx, sy, reached);
    for (std::size_t i = 0; i < g.geometry.cells(); ++i)
      ASSERT_EQ(reached[i] != 0, full.reachable(i)) << "grid " << t << " cell " << i;
    // A few random targets (some unreachable, some none at all).
    std::vector<std::uint8_t> target(g.geometry.cells(), 0);
    const int n = static_cast<int>(rng.below(4));
    double want = std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k) {
      const std::size_t i = rng.below(g.geometry.cells());
      target[i] = 1;
      want = std::min(want, full.distance_m[i]);
    }
    const double got = search.runToNearest(g, sx, sy, target, part);
    EXPECT_EQ(got, want) << "grid " << t;
    for (std::size_t i = 0; i < g.geometry.cells(); ++i) {
      if (full.distance_m[i] <= want) {
        // Settled: the full search's distance and parent.
        ASSERT_EQ(part.distance_m[i], full.distance_m[i]) << "grid " << t << " cell " << i;
        ASSERT_EQ(part.parent[i], full.parent[i]) << "grid " << t << " cell " << i;
      } else {
        ASSERT_GT(part.distance_m[i], want) << "grid " << t << " cell " << i;
      }
    }
  }
}

std::vector<std::size_t> gridWalk(const GridGeometry& g, double x0, double y0, double x1,
                                  double y1) {
  std::vector<std::size_t> cells;
  traverseGridCells(g, x0, y0, x1, y1, [&](std::size_t i) { cells.push_back(i); });
  return cells;
}

TEST(MappingGridSearch, GridWalkEntersAndLeavesTheGrid) {
  const GridGeometry g = geometry(4, 3, 1.0);
  // Along row 1 from x = -1.5 to 6.5: cells 4..7 only, the end cell (6, 1) is off the grid.
  EXPECT_EQ(gridWalk(g, -1.5, 1.5, 6.5, 1.5), (std::vector<std::size_t>{4, 5, 6, 7}));
  // Downwards from inside, out through the bottom: (2, 2), (2, 1), (2, 0).
  EXPECT_EQ(gridWalk(g, 2.5, 2.5, 2.5, -3.0), (std::vector<std::size_t>{10, 6, 2}));
  // Ending inside: the end cell comes last, once.
  EXPECT_EQ(gridWalk(g, 0.5, 0.5, 2.5, 0.5), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_TRUE(gridWalk(g, -2.0, -1.0, -0.5, 5.0).empty());
}

TEST(MappingGridSearch, GridWalkIsTheUnclippedWalkOnTheGrid) {
  Rng rng(7);
  for (int t = 0; t < 3000; ++t) {
    GridGeometry g =
        geometry(1 + static_cast<int>(rng.below(30)), 1 + static_cast<int>(rng.below(30)), 0.05);
    g.origin_x_m = rng.uniform(-1.0, 1.0);
    g.origin_y_m = rng.uniform(-1.0, 1.0);
    const double x_lo = g.origin_x_m - 0.5, x_hi = g.origin_x_m + g.width * 0.05 + 0.5;
    const double y_lo = g.origin_y_m - 0.5, y_hi = g.origin_y_m + g.height * 0.05 + 0.5;
    const double x0 = rng.uniform(x_lo, x_hi), y0 = rng.uniform(y_lo, y_hi);
    // Every seventh segment axis-parallel (one step direction only).
    const double x1 = t % 7 == 0 ? x0 : rng.uniform(x_lo, x_hi);
    const double y1 = t % 7 == 3 ? y0 : rng.uniform(y_lo, y_hi);
    std::vector<std::size_t> want;
    traverseCells(g, x0, y0, x1, y1, [&](int ix, int iy) {
      if (g.contains(ix, iy)) want.push_back(g.index(ix, iy));
    });
    ASSERT_EQ(gridWalk(g, x0, y0, x1, y1), want) << t;
  }
}

TEST(MappingGridSearch, SensorOffTheGridMapsTheCellsItsBeamCrosses) {
  MappingParams p;
  p.rule = "logodds";
  OccupancyGrid map(geometry(20, 10, 0.1), p);
  LidarScan s;
  s.range_min_m = 0.02;
  s.range_max_m = 2.0;
  s.ranges_m = {1.03};
  map.integrate(s, {-0.5, 0.55, 0.0});  // end x = 0.53: cell 5
  for (int ix = 0; ix < 5; ++ix) EXPECT_DOUBLE_EQ(map.value(ix, 5), p.logodds.free) << ix;
  EXPECT_DOUBLE_EQ(map.value(5, 5), p.logodds.occ);
  EXPECT_FALSE(map.observed(6, 5));
}

}  // namespace
}  // namespace ab
