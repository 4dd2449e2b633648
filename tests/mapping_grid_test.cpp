// Occupancy grid updates (log-odds tracing, the reference project's threshold), the true map's cell
// rule on rotated boxes, and the reachable free space: on hand-made grids with known cells.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mapping_test_support.hpp"
#include "robot/mapping/occupancy_grid.hpp"
#include "robot/mapping/true_map.hpp"

namespace ab {
namespace {

GridGeometry grid20x10() {
  GridGeometry g;
  g.resolution_m = 0.1;
  g.width = 20;
  g.height = 10;
  return g;
}

// One beam straight along +x from the base at (0.05, 0.55); the sensor sits on the base.
LidarScan oneBeam(double range_m, double range_max_m = 1.5) {
  LidarScan s;
  s.range_min_m = 0.02;
  s.range_max_m = range_max_m;
  s.ranges_m = {range_m};
  return s;
}

TEST(MappingGrid, LogOddsPassesCellsBeforeTheHitAndHitsTheEndCell) {
  MappingParams p;
  p.rule = "logodds";
  OccupancyGrid map(grid20x10(), p);
  map.integrate(oneBeam(1.0), {0.05, 0.55, 0.0});  // end point x = 1.05: cell 10
  for (int ix = 0; ix < 10; ++ix) {
    EXPECT_TRUE(map.observed(ix, 5)) << ix;
    EXPECT_DOUBLE_EQ(map.value(ix, 5), p.logodds.free) << ix;
  }
  EXPECT_DOUBLE_EQ(map.value(10, 5), p.logodds.occ);
  EXPECT_TRUE(map.occupied(10, 5));
  EXPECT_FALSE(map.observed(11, 5));
  EXPECT_FALSE(map.observed(5, 4));
  EXPECT_FALSE(map.observed(5, 6));
  const CellMap cells = map.cellMap();
  EXPECT_EQ(cells.at(3, 5), Cell::Free);
  EXPECT_EQ(cells.at(10, 5), Cell::Occupied);
  EXPECT_EQ(cells.at(12, 5), Cell::Unknown);
}

TEST(MappingGrid, CountsEveryCellUpdateOfEverySweep) {
  MappingParams p;
  OccupancyGrid map(grid20x10(), p);
  EXPECT_EQ(map.cellsTouched(), 0u);
  map.integrate(oneBeam(1.0), {0.05, 0.55, 0.0});  // cells 0..10 of row 5
  EXPECT_EQ(map.cellsTouched(), 11u);
  // The same cells again count again (the work, not the distinct cells); a max-range beam
  // passes the cells up to range_max (x = 1.55: cells 0..15).
  map.integrate(oneBeam(1.0), {0.05, 0.55, 0.0});
  map.integrate(oneBeam(std::numeric_limits<double>::infinity()), {0.05, 0.55, 0.0});
  EXPECT_EQ(map.cellsTouched(), 11u + 11u + 16u);
}

TEST(MappingGrid, GrazingBeamMarksOnlyTheCellsItCrosses) {
  // From (0.05, 0.51) to (1.85, 0.61): the beam enters row 6 at y = 0.6, x = 0.05 + 1.8 * 0.9 =
  // 1.67, i.e. in cell 16. A Bresenham line would switch rows near its middle.
  MappingParams p;
  OccupancyGrid map(grid20x10(), p);
  LidarScan s = oneBeam(std::hypot(1.8, 0.1), 2.0);
  map.integrate(s, {0.05, 0.51, std::atan2(0.1, 1.8)});
  for (int ix = 0; ix <= 16; ++ix) EXPECT_TRUE(map.observed(ix, 5)) << ix;
  for (int ix = 0; ix < 16; ++ix) EXPECT_FALSE(map.observed(ix, 6)) << ix;
  EXPECT_DOUBLE_EQ(map.value(16, 6), p.logodds.free);
  EXPECT_DOUBLE_EQ(map.value(17, 6), p.logodds.free);
  EXPECT_TRUE(map.occupied(18, 6));
  EXPECT_FALSE(map.observed(17, 5));
}

TEST(MappingGrid, MaxRangeBeamClearsUpToRangeMaxAndHitsNothing) {
  MappingParams p;
  OccupancyGrid map(grid20x10(), p);
  map.integrate(oneBeam(std::numeric_limits<double>::infinity()), {0.05, 0.55, 0.0});
  for (int ix = 0; ix <= 15; ++ix) EXPECT_DOUBLE_EQ(map.value(ix, 5), p.logodds.free) << ix;
  EXPECT_FALSE(map.observed(16, 5));
  // Too short to be a reading: ignored.
  OccupancyGrid other(grid20x10(), p);
  other.integrate(oneBeam(0.01), {0.05, 0.55, 0.0});
  EXPECT_FALSE(other.observed(0, 5));
}

TEST(MappingGrid, LogOddsClampsAndFreesAgain) {
  MappingParams p;
  OccupancyGrid map(grid20x10(), p);
  for (int k = 0; k < 10; ++k) map.integrate(oneBeam(1.0), {0.05, 0.55, 0.0});
  EXPECT_DOUBLE_EQ(map.value(10, 5), p.logodds.max);  // 10 * 0.85 clamped to 3.5
  EXPECT_DOUBLE_EQ(map.value(4, 5), p.logodds.min);   // 10 * -0.4 clamped to -2
  // Clamping keeps the map able to change: 9 passes (3.5 - 9 * 0.4 = -0.1) free the cell.
  for (int k = 0; k < 9; ++k) map.integrate(oneBeam(1.3), {0.05, 0.55, 0.0});
  EXPECT_FALSE(map.occupied(10, 5));
}

TEST(MappingGrid, HitCountRuleNeedsMoreThan200HitsAndNeverFrees) {
  MappingParams p;
  p.rule = "hit_count";
  OccupancyGrid map(grid20x10(), p);
  for (int k = 0; k < 199; ++k) map.integrate(oneBeam(1.0), {0.05, 0.55, 0.0});
  EXPECT_NEAR(map.value(10, 5), 199 * 0.003, 1e-12);
  EXPECT_FALSE(map.occupied(10, 5));  // 0.597 <= 0.6
  map.integrate(oneBeam(1.0), {0.05, 0.55, 0.0});
  map.integrate(oneBeam(1.0), {0.05, 0.55, 0.0});
  EXPECT_TRUE(map.occupied(10, 5));  // 0.603 > 0.6
  for (int k = 0; k < 200; ++k) map.integrate(oneBeam(1.0), {0.05, 0.55, 0.0});
  EXPECT_DOUBLE_EQ(map.value(10, 5), 1.0);  // capped
  // Passed cells are observed but keep 0; a later pass through the hit cell does not free it.
  EXPECT_TRUE(map.observed(4, 5));
  EXPECT_DOUBLE_EQ(map.value(4, 5), 0.0);
  for (int k = 0; k < 500; ++k) map.integrate(oneBeam(1.3), {0.05, 0.55, 0.0});
  EXPECT_TRUE(map.occupied(10, 5));
}

TEST(MappingGrid, MountOffsetAndYawPlaceTheBeam) {
  MappingParams p;
  OccupancyGrid map(grid20x10(), p);
  LidarScan s = oneBeam(0.5);
  s.mount_x_m = 0.2;  // sensor 0.2 m ahead of the base, base facing +y
  map.integrate(s, {1.05, 0.15, M_PI / 2});
  // Sensor at (1.05, 0.35), beam along +y to y = 0.85: cells (10, 3..7) passed, (10, 8) hit.
  EXPECT_FALSE(map.observed(10, 1));
  for (int iy = 3; iy <= 7; ++iy) EXPECT_DOUBLE_EQ(map.value(10, iy), p.logodds.free) << iy;
  EXPECT_TRUE(map.occupied(10, 8));
}

TEST(MappingTruth, FloorGeometryOfTheStore) {
  StorePlan w;  // 30 x 16.1 at the origin
  const GridGeometry g = floorGeometry(w, 0.05);
  EXPECT_EQ(g.width, 600);
  EXPECT_EQ(g.height, 322);
  EXPECT_DOUBLE_EQ(g.origin_x_m, -15.0);
  EXPECT_DOUBLE_EQ(g.origin_y_m, -8.05);
}

TEST(MappingTruth, AxisAlignedBoxCoversExactlyItsCellsNotTheTouchingOnes) {
  StorePlan w;
  w.floor_size_m = {10.0, 10.0};
  w.floor_center_m = {5.0, 5.0};
  w.walls = {test::box(3.0, 3.0, 2.0, 2.0)};  // [2, 4] x [2, 4]
  const BinaryGrid g = rasterizeWorld(w, floorGeometry(w, 1.0));
  int count = 0;
  for (int iy = 0; iy < 10; ++iy)
    for (int ix = 0; ix < 10; ++ix) count += g.occupied[g.geometry.index(ix, iy)];
  EXPECT_EQ(count, 4);
  EXPECT_TRUE(g.blocked(2, 2) && g.blocked(3, 3) && g.blocked(2, 3) && g.blocked(3, 2));
}

TEST(MappingTruth, RotatedBoxCoversCellsThatOverlapItsDiamond) {
  // A 2 x 2 box turned 45 degrees about (5, 5) is the diamond |x-5| + |y-5| < sqrt(2). A unit
  // cell overlaps it iff the cell's point nearest (5, 5) in L1 is closer than sqrt(2).
  StorePlan w;
  w.floor_size_m = {10.0, 10.0};
  w.floor_center_m = {5.0, 5.0};
  w.tables = {test::box(5.0, 5.0, 2.0, 2.0, M_PI / 4)};
  const BinaryGrid g = rasterizeWorld(w, floorGeometry(w, 1.0));
  int count = 0;
  for (int iy = 0; iy < 10; ++iy) {
    for (int ix = 0; ix < 10; ++ix) {
      const double nx = std::clamp(5.0, double(ix), ix + 1.0),
                   ny = std::clamp(5.0, double(iy), iy + 1.0);
      const bool expected = std::abs(nx - 5.0) + std::abs(ny - 5.0) < std::sqrt(2.0);
      EXPECT_EQ(g.occupied[g.geometry.index(ix, iy)] != 0, expected) << ix << "," << iy;
      count += expected;
    }
  }
  EXPECT_EQ(count, 12);
}

TEST(MappingTruth, ReachableFreeExcludesFloorOutsideTheWalls) {
  StorePlan w;
  w.floor_size_m = {10.0, 10.0};
  w.floor_center_m = {5.0, 5.0};
  // A closed 6 x 6 ring of 1 m walls around [2, 8]^2: inside free area 4 x 4.
  w.walls = {test::box(2.5, 5.0, 1.0, 6.0), test::box(7.5, 5.0, 1.0, 6.0),
             test::box(5.0, 2.5, 6.0, 1.0), test::box(5.0, 7.5, 6.0, 1.0)};
  const BinaryGrid g = rasterizeWorld(w, floorGeometry(w, 0.5));
  const auto inside = reachableFree(g, 5.0, 5.0);
  int n = 0;
  for (auto v : inside) n += v;
  EXPECT_EQ(n, 64);  // (4 / 0.5)^2
  const auto outside = reachableFree(g, 0.5, 0.5);
  n = 0;
  for (auto v : outside) n += v;
  EXPECT_EQ(n, 400 - 64 - (144 - 64));          // all cells minus inside minus the ring
  EXPECT_EQ(reachableFree(g, 2.5, 5.0)[0], 0);  // from inside a wall: nothing
}

}  // namespace
}  // namespace ab
