// Shortest paths over a grid's free cells (Dijkstra, 8-connected, step cost = centre distance):
// path distances for choosing frontiers and a cell path to drive along. Not the planner (that is
// OMPL in robot/planning) nor the optimal reference (the visibility graph).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "robot/geom/grid_map.hpp"

namespace ab {

struct PathField {
  GridGeometry geometry;
  std::vector<double> distance_m;    // +inf where unreachable
  std::vector<std::int32_t> parent;  // predecessor cell index, -1 at the source and unreachable

  bool reachable(std::size_t i) const { return std::isfinite(distance_m[i]); }
};

// Distances from cell (sx, sy) through cells with passable[i] == 0 (the convention of
// BinaryGrid: 0 = free). A diagonal step needs both side cells free, so paths never cut an
// obstacle's corner. The source counts as free even when it is not. Ties are broken by cell
// index, so the result is deterministic.
PathField gridDijkstra(const BinaryGrid& blocked, int sx, int sy);

// gridDijkstra with buffers kept between searches (an explorer searches once per goal on a map
// of one size): run() gives the same field and allocates only when the grid grows.
class GridDijkstra {
 public:
  void run(const BinaryGrid& blocked, int sx, int sy, PathField& out);
  // run() stopped once the nearest cell with target[i] != 0 is settled, with every other target
  // at the same distance: those cells' distances and parents, and those of every cell nearer,
  // are run()'s; the rest read run()'s value or more (+inf when not reached yet). Returns the
  // least target distance (+inf when no target is reachable).
  double runToNearest(const BinaryGrid& blocked, int sx, int sy,
                      const std::vector<std::uint8_t>& target, PathField& out);
  // The cells run() reaches (1) and the others (0), by a flood fill over the same moves.
  void reach(const BinaryGrid& blocked, int sx, int sy, std::vector<std::uint8_t>& out);

 private:
  struct Open {
    double d;
    std::uint32_t i;   // cell index (grids below 2^32 cells): the tie-break
    std::uint32_t pi;  // the same cell in padded_
  };
  // The open entries of one step length, first in first out (head is the front).
  struct Fifo {
    std::vector<Open> items;
    std::size_t head = 0;

    bool empty() const { return head == items.size(); }
    void push(const Open& e);
    // Moves the entries at the front with distance d to `out`.
    void take(double d, std::vector<Open>& out);
  };
  // The blocked cells with a ring of blocked cells around the grid, so neighbours need no
  // bounds checks.
  std::vector<std::uint8_t> padded_;
  Fifo straight_, diagonal_;
  std::vector<Open> ties_;  // the entries at the least open distance
  struct Cell {
    std::uint32_t i, pi;  // as in Open
  };
  std::vector<Cell> flood_;  // reach()'s stack

  void pad(const BinaryGrid& blocked);  // fills padded_
  double search(const BinaryGrid& blocked, int sx, int sy, const std::uint8_t* target,
                PathField& f);
};

// Cell centres from the source to cell `goal` (empty when unreachable).
std::vector<Eigen::Vector2d> extractPath(const PathField& field, std::size_t goal);

// The free cell nearest to (ix, iy) by Euclidean cell distance within max_cells, or -1.
// Ties go to the lower index.
std::int64_t nearestFreeCell(const BinaryGrid& blocked, int ix, int iy, int max_cells);

}  // namespace ab
