// The likelihood field's distances against hand-computed ones: surfaces on cell edges (solid
// raster), at hit-cell centres (built map), at the store plan's exact box faces (also where a
// face falls inside a cell and where two boxes touch), below a cell by interpolation, and which
// points a built map has seen.
#include <gtest/gtest.h>

#include "mapping_test_support.hpp"
#include "robot/mapping/likelihood_field.hpp"

namespace ab {
namespace {

// A 6 x 6 m floor with origin (0, 0) and one box.
StorePlan oneBox(double cx, double cy, double sx, double sy) {
  StorePlan w;
  w.floor_size_m = {6.0, 6.0};
  w.floor_center_m = {3.0, 3.0};
  w.walls = {test::box(cx, cy, sx, sy)};
  return w;
}

TEST(MappingLikelihoodField, SolidRasterMeasuresToTheCellEdges) {
  // Block [2, 3]^2 on a 0.1 m grid: its faces lie on cell edges.
  const StorePlan w = oneBox(2.5, 2.5, 1.0, 1.0);
  const LikelihoodField f(rasterizeWorld(w, floorGeometry(w, 0.1)), 2.0,
                          ObstacleSurface::CellEdges);
  EXPECT_NEAR(f.distance_m(2.0, 2.55), 0.0, 1e-6);    // on the west face
  EXPECT_NEAR(f.distance_m(1.7, 2.55), 0.3, 1e-6);    // 0.3 m west of it
  EXPECT_NEAR(f.distance_m(1.93, 2.55), 0.07, 1e-6);  // between cell centres: interpolated
  EXPECT_NEAR(f.distance_m(2.25, 2.55), 0.25, 1e-6);  // inside: depth below the face
  EXPECT_DOUBLE_EQ(f.distance_m(-1.0, 2.55), 2.0);    // off the grid
  EXPECT_DOUBLE_EQ(f.distance_m(2.55, 5.5), 2.0);     // farther than the clamp
}

TEST(MappingLikelihoodField, HitCellsMeasureToTheirCentres) {
  // A built map's wall: one row of hit cells at y in [2.0, 2.1) on a 0.1 m grid, centre 2.05.
  StorePlan w;
  w.floor_size_m = {6.0, 6.0};
  w.floor_center_m = {3.0, 3.0};
  BinaryGrid map{floorGeometry(w, 0.1), {}};
  map.occupied.assign(map.geometry.cells(), 0);
  for (int ix = 10; ix < 40; ++ix) map.occupied[map.geometry.index(ix, 20)] = 1;
  const LikelihoodField f(map, 2.0);
  EXPECT_NEAR(f.distance_m(2.55, 2.05), 0.0, 1e-6);
  EXPECT_NEAR(f.distance_m(2.55, 2.45), 0.4, 1e-6);
  EXPECT_NEAR(f.distance_m(2.55, 1.72), 0.33, 1e-6);  // interpolated between centres
  EXPECT_TRUE(f.known(2.55, 2.45));                   // a BinaryGrid knows every cell
}

TEST(MappingLikelihoodField, SolidBlockInteriorIsFarFromItsSurfaceCells) {
  // Read with CellCentres, a solid raster's inside measures to its surface cells, not 0.
  const StorePlan w = oneBox(2.5, 2.5, 1.0, 1.0);
  const LikelihoodField f(rasterizeWorld(w, floorGeometry(w, 0.1)), 2.0);
  EXPECT_NEAR(f.distance_m(2.55, 2.55), 0.4, 1e-6);  // 4 cells from the nearest surface cell
  EXPECT_NEAR(f.distance_m(2.05, 2.55), 0.0, 1e-6);
}

TEST(MappingLikelihoodField, PlanFacesInsideACellAreExact) {
  // West face at x = 2.02 and south face at y = 1.97, both inside 0.05 m cells: a raster puts
  // them on the next cell edges out, 2 and 1.95, 2 cm off.
  const StorePlan w = oneBox(2.52, 2.47, 1.0, 1.0);
  const GridGeometry g = floorGeometry(w, 0.05);
  const LikelihoodField exact(w, g, 2.0);
  for (double x : {1.6, 1.83, 1.99, 2.01}) EXPECT_NEAR(exact.distance_m(x, 2.5), 2.02 - x, 2e-3);
  EXPECT_NEAR(exact.distance_m(2.5, 1.9), 0.07, 2e-3);
  EXPECT_NEAR(exact.distance_m(2.06, 2.5), 0.04, 2e-3);  // inside, 4 cm below the face
  EXPECT_NEAR(exact.distance_m(1.5, 1.5), std::hypot(0.52, 0.47), 2e-3);  // off the corner
  const LikelihoodField raster(rasterizeWorld(w, g), 2.0, ObstacleSurface::CellEdges);
  EXPECT_NEAR(raster.distance_m(1.6, 2.5), 0.40, 2e-3);  // the raster's face at x = 2.0
}

TEST(MappingLikelihoodField, TouchingBoxesHaveNoFaceBetweenThem) {
  // Two 1 x 0.5 m units back to back along y = 2.5 (as the store's island pairs stand).
  StorePlan w = oneBox(2.5, 2.25, 1.0, 0.5);
  w.walls.push_back(test::box(2.5, 2.75, 1.0, 0.5));
  const LikelihoodField f(w, floorGeometry(w, 0.05), 2.0);
  // 2 cm from the shared face, 48 cm from the real ones (y = 2 and 3), 48 cm from x = 2 and 3.
  EXPECT_NEAR(f.distance_m(2.5, 2.52), 0.48, 0.03);
  EXPECT_NEAR(f.distance_m(2.5, 3.1), 0.1, 2e-3);
}

TEST(MappingLikelihoodField, BuiltMapKnowsOnlyWhatItHasSeen) {
  StorePlan w;
  w.floor_size_m = {4.0, 4.0};
  w.floor_center_m = {2.0, 2.0};
  CellMap m;
  m.geometry = floorGeometry(w, 0.1);
  m.cells.assign(m.geometry.cells(), Cell::Unknown);
  for (int ix = 0; ix < 20; ++ix)
    for (int iy = 0; iy < 40; ++iy)
      m.cells[m.geometry.index(ix, iy)] = ix == 19 ? Cell::Occupied : Cell::Free;
  const LikelihoodField f(m, 2.0);
  EXPECT_TRUE(f.known(1.0, 1.0));
  EXPECT_TRUE(f.known(1.95, 1.0));   // the occupied column
  EXPECT_FALSE(f.known(2.05, 1.0));  // beyond it, unseen
  EXPECT_FALSE(f.known(-0.5, 1.0));  // off the grid
  EXPECT_NEAR(f.distance_m(1.55, 1.05), 0.4, 1e-6);
  EXPECT_NEAR(f.distance_m(2.55, 1.05), 0.6, 1e-6);  // unknown counts as free for distances
}

}  // namespace
}  // namespace ab
