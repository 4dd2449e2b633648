// Distance from any point to the nearest obstacle surface of a map (exact Euclidean distance
// transforms, cv::distanceTransform, sampled at cell centres and interpolated bilinearly so the
// field resolves positions below a cell), clamped: the lookup table of the likelihood-field model.
#pragma once

#include <cstdint>
#include <vector>

#include "robot/api/store_plan.hpp"
#include "robot/geom/grid_map.hpp"
#include "robot/mapping/cell_map.hpp"

namespace ab {

// Where a map's obstacle surfaces lie in its cells.
enum class ObstacleSurface {
  // The cells are the raster of solid boxes (the true map): a surface runs along the edges
  // between obstacle and free cells, so the field is the absolute signed distance to those edges
  // (points inside an obstacle read their depth below its surface).
  CellEdges,
  // The cells are where lidar beams ended (a built map): each hit cell's centre is the best guess
  // of a surface point, so the field is the distance to the nearest centre of an obstacle cell
  // on an obstacle's surface (one with a free 4-neighbour; inside a solid block points read
  // their distance to its surface cells, not 0).
  CellCentres,
};

class LikelihoodField {
 public:
  // Cells farther than max_dist_m from a surface read max_dist_m.
  LikelihoodField(const BinaryGrid& map, double max_dist_m,
                  ObstacleSurface surface = ObstacleSurface::CellCentres);
  // The known store plan's walls, shelf units and tables themselves on `geometry`: outside the
  // boxes the samples are the exact distance to the nearest box, so faces that do not lie on
  // cell edges are where they are (a raster moves them out to the next edge, up to a cell:
  // the north wall's face at y = 7.32 would read 2 cm off and pull the belief by as much).
  // Inside, the depth is measured on the raster of cells whose centre is inside a box (half a
  // cell at worst), so boxes that touch (the back-to-back shelf units) have no face between them.
  LikelihoodField(const StorePlan& plan, const GridGeometry& geometry, double max_dist_m);
  // A built map with its unknown cells: surfaces at the Occupied cells' centres (CellCentres),
  // and known() says which points the map has seen.
  LikelihoodField(const CellMap& map, double max_dist_m);

  // Distance (m) from the point to the nearest surface, bilinear between the four nearest cell
  // centres; max_dist_m off the grid (amcl does the same: beams that leave the map count as far
  // from everything).
  double distance_m(double x_m, double y_m) const;
  const GridGeometry& geometry() const { return geometry_; }
  // False where the point's cell was never observed (only maps made from a CellMap have such
  // cells) or is off the grid: a beam ending there says nothing about the pose, since the map
  // does not know what stands there yet.
  bool known(double x_m, double y_m) const;

 private:
  // Every sample at max_dist_m; the public constructors fill them in.
  LikelihoodField(const GridGeometry& geometry, double max_dist_m, bool is_signed);
  void setSample(int ix, int iy, double d_m);  // clamped to +-max_dist_m

  GridGeometry geometry_;
  float max_dist_m_;
  double inv_resolution_;
  // (width + 2) x (height + 2) samples at the cell centres, with a border ring of max_dist_m so
  // the bilinear lookup never leaves the table. For CellEdges the samples are signed (negative
  // inside obstacles) and the absolute value is taken after interpolation, so the field's zero
  // falls on the edge between an obstacle and a free cell instead of on either cell's centre.
  std::vector<float> samples_;
  int stride_;
  bool signed_;
  std::vector<std::uint8_t> observed_;  // per cell; empty when every cell is known
};

// Inflates obstacles: a cell becomes an obstacle when its centre lies within radius_m of the
// centre of an obstacle cell (exact Euclidean distances, as cv::distanceTransform gives them).
BinaryGrid inflate(const BinaryGrid& map, double radius_m);

}  // namespace ab
