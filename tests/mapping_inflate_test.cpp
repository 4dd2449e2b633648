// inflate() against brute force: on random grids of several sizes and densities, at radii
// that are and are not whole cell counts (including the exploration's 0.45 m on 0.05 m cells
// and a radius wide enough for the distance-transform path), a cell is blocked exactly when an
// obstacle cell's centre lies within the radius of its centre.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "robot/mapping/likelihood_field.hpp"
#include "robot/rng/rng.hpp"

namespace ab {
namespace {

BinaryGrid randomGrid(int width, int height, double resolution_m, double density,
                      std::uint64_t seed) {
  BinaryGrid g;
  g.geometry.resolution_m = resolution_m;
  g.geometry.width = width;
  g.geometry.height = height;
  g.occupied.assign(g.geometry.cells(), 0);
  Rng rng(seed);
  for (std::uint8_t& c : g.occupied) c = rng.uniform(0.0, 1.0) < density ? 1 : 0;
  return g;
}

// Every cell against every obstacle cell (slow, obviously right).
std::vector<std::uint8_t> bruteForce(const BinaryGrid& map, double radius_m) {
  const GridGeometry& g = map.geometry;
  const double r_cells = radius_m / g.resolution_m;
  std::vector<std::uint8_t> out(g.cells(), 0);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      for (int oy = 0; oy < g.height && !out[g.index(x, y)]; ++oy)
        for (int ox = 0; ox < g.width; ++ox) {
          if (!map.occupied[g.index(ox, oy)]) continue;
          const double dx = ox - x, dy = oy - y;
          if (dx * dx + dy * dy <= r_cells * r_cells) {
            out[g.index(x, y)] = 1;
            break;
          }
        }
  return out;
}

TEST(MappingInflate, MatchesBruteForceOnRandomGrids) {
  struct Case {
    int width, height;
    double resolution_m, density, radius_m;
  };
  const Case cases[] = {
      {37, 23, 0.05, 0.01, 0.45},   // the exploration's radius: 9 cells
      {40, 31, 0.05, 0.03, 0.35},   // just under 7 cells
      {29, 41, 0.05, 0.002, 0.123},  // 2.46 cells
      {33, 33, 0.1, 0.05, 0.0},     // the obstacle cells themselves
      {25, 18, 0.1, 0.02, 0.1},     // one cell: the 4-neighbours
      {60, 12, 0.05, 0.004, 1.42},  // 28.4 cells: past the disk, the transform's threshold
      {20, 20, 0.05, 0.0, 0.45},    // no obstacle at all
  };
  std::uint64_t seed = 1;
  for (const Case& c : cases) {
    const BinaryGrid map = randomGrid(c.width, c.height, c.resolution_m, c.density, seed++);
    const BinaryGrid got = inflate(map, c.radius_m);
    EXPECT_EQ(got.occupied, bruteForce(map, c.radius_m))
        << c.width << " x " << c.height << " cells, radius " << c.radius_m << " m";
    EXPECT_EQ(got.geometry.width, c.width);
  }
}

TEST(MappingInflate, OneObstacleCellBecomesADisk) {
  BinaryGrid map = randomGrid(21, 21, 0.05, 0.0, 1);
  map.occupied[map.geometry.index(10, 10)] = 1;
  const BinaryGrid got = inflate(map, 0.155);  // 3.1 cells
  int blocked = 0;
  for (std::uint8_t c : got.occupied) blocked += c;
  EXPECT_EQ(blocked, 29);  // the lattice points within radius 3.1 of the origin
  EXPECT_TRUE(got.blocked(13, 10));
  EXPECT_FALSE(got.blocked(13, 11));  // sqrt(10) > 3.1
  EXPECT_TRUE(got.blocked(12, 12));   // sqrt(8) < 3.1
}

}  // namespace
}  // namespace ab
