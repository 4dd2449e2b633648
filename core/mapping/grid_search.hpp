// Shortest paths over a grid's free cells (Dijkstra, 8-connected, step cost = centre distance):
// path distances for choosing frontiers and a cell path to drive along. Not the planner (that is
// OMPL in core/planning) nor the optimal reference (the visibility graph).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geom/grid_map.hpp"

namespace ab {

struct PathField {
  GridGeometry geometry;
  std::vector<double> distance_m;    // +inf where unreachable
  std::vector<std::int32_t> parent;  // predecessor cell index, -1 at the source and unreachable

  bool reachable(std::size_t i) const;
};

// Distances from cell (sx, sy) through cells with passable[i] == 0 (the convention of
// BinaryGrid: 0 = free). A diagonal step needs both side cells free, so paths never cut an
// obstacle's corner. The source counts as free even when it is not. Ties are broken by cell
// index, so the result is deterministic.
PathField gridDijkstra(const BinaryGrid& blocked, int sx, int sy);

// Cell centres from the source to cell `goal` (empty when unreachable).
std::vector<Eigen::Vector2d> extractPath(const PathField& field, std::size_t goal);

// The free cell nearest to (ix, iy) by Euclidean cell distance within max_cells, or -1.
// Ties go to the lower index.
std::int64_t nearestFreeCell(const BinaryGrid& blocked, int ix, int iy, int max_cells);

}  // namespace ab
