// Distance from any point to the nearest obstacle surface cell of a map (exact Euclidean distance
// transform, cv::distanceTransform), clamped: the lookup table of the likelihood-field beam model.
#pragma once

#include <vector>

#include "core/geom/grid_map.hpp"

namespace ab {

class LikelihoodField {
 public:
  // Distances are between cell centres, to the nearest obstacle cell on an obstacle's surface
  // (one with a free 4-neighbour), so points inside a solid obstacle are far too; cells farther
  // than max_dist_m read max_dist_m.
  LikelihoodField(const BinaryGrid& map, double max_dist_m);

  // Distance (m) from the point's cell to the nearest obstacle cell; max_dist_m outside the grid
  // (amcl does the same: beams that leave the map count as far from everything).
  double distance_m(double x_m, double y_m) const;
  const GridGeometry& geometry() const { return geometry_; }

 private:
  GridGeometry geometry_;
  double max_dist_m_;
  std::vector<float> dist_m_;
};

// Inflates obstacles: a cell becomes an obstacle when its centre lies within radius_m of the
// centre of an obstacle cell (same distance transform).
BinaryGrid inflate(const BinaryGrid& map, double radius_m);

}  // namespace ab
