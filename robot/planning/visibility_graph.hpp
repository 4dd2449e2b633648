// The exact reference: the shortest path in the configuration space (closure of the free cells)
// by a visibility graph over the convex corners of blocked cells, searched with Dijkstra.
// The free space is a union of closed squares, so a shortest path is a polyline that bends only
// at convex corners of the blocked region; edges use the same segment test as the planners.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "robot/geom/grid_map.hpp"

namespace ab {

struct ShortestPath {
  bool found = false;
  std::vector<Eigen::Vector2d> points_m;  // start, corners..., goal (world coordinates)
  double length_m = 0.0;
};

class VisibilityGraph {
 public:
  // Builds the corner-to-corner graph once per configuration space (the expensive part).
  // Corners: lattice vertices with exactly one blocked cell among the four around them, or two
  // diagonally opposite ones. Corner pairs are joined only when the segment is tangent to the
  // blocked cells at both ends (a shortest path never bends around a corner otherwise) and free.
  explicit VisibilityGraph(BinaryGrid cspace);

  // Start and goal are joined to every visible corner (and to each other), then Dijkstra.
  // Not found when either end is not a valid point or no path exists.
  ShortestPath shortestPath(const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m) const;

  std::size_t corners() const { return corners_.size(); }
  std::size_t edges() const;  // corner-to-corner edges
  const BinaryGrid& cspace() const { return cspace_; }

 private:
  struct Corner {
    Eigen::Vector2d q;  // grid units, integer coordinates
    int sx, sy;         // quadrant of (one of) its blocked cell(s): ±1 each
  };
  bool tangent(const Corner& c, const Eigen::Vector2d& direction) const;

  BinaryGrid cspace_;
  std::vector<Corner> corners_;
  std::vector<std::vector<std::pair<int, double>>> adjacency_;  // (corner, length in grid units)
};

}  // namespace ab
