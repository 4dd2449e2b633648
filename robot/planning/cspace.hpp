// The robot's configuration space on a grid: the round robot's centre may be anywhere in the
// closure of the free cells of the map inflated by footprint radius + margin. One definition of
// "free" (points, segments) shared by the OMPL validity checker and the exact reference.
#pragma once

#include <Eigen/Core>

#include "robot/geom/grid_map.hpp"

namespace ab {

// Inflation rule: a cell is blocked when it is an obstacle or the Euclidean distance between its
// closed square and the closed square of some obstacle cell (outside the grid counts as
// obstacle) is < radius_m. So every point in a free cell's closed square is at least radius_m
// from every obstacle cell: a robot disc of that radius centred on a valid path never overlaps
// an obstacle cell's interior. Radius 0 returns the map unchanged.
BinaryGrid inflateGrid(const BinaryGrid& obstacles, double radius_m);

// Grid units: u = (x - origin_x) / resolution; cell ix covers [ix, ix + 1).
inline Eigen::Vector2d toGrid(const GridGeometry& g, const Eigen::Vector2d& p_m) {
  return {(p_m.x() - g.origin_x_m) / g.resolution_m, (p_m.y() - g.origin_y_m) / g.resolution_m};
}
inline Eigen::Vector2d toWorld(const GridGeometry& g, const Eigen::Vector2d& q) {
  return {g.origin_x_m + q.x() * g.resolution_m, g.origin_y_m + q.y() * g.resolution_m};
}

// A point (grid units) is valid when it lies in the closed square of at least one free cell.
// On a cell edge or vertex all cells touching it are candidates, so paths may touch blocked
// cells and pass a corner but never run along an edge between two blocked cells.
bool pointFree(const BinaryGrid& cspace, const Eigen::Vector2d& q);

// Exact segment test (grid units), a supercover traversal: the segment is cut where it crosses
// grid lines; every piece must lie in the closed square of a free cell (a piece inside a cell:
// that cell; a piece along a grid line: either side). Equivalent to "every point of the segment
// is a valid point". `last_free_t`, if given, receives the segment parameter in [0, 1] of the
// start of the first invalid piece (1 when the whole segment is free).
bool segmentFree(const BinaryGrid& cspace, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 double* last_free_t = nullptr);

// The same tests on world coordinates (metres).
bool pointFreeWorld(const BinaryGrid& cspace, const Eigen::Vector2d& p_m);
bool segmentFreeWorld(const BinaryGrid& cspace, const Eigen::Vector2d& a_m,
                      const Eigen::Vector2d& b_m);

}  // namespace ab
