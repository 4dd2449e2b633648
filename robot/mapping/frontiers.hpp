// Frontiers (Yamauchi 1997): free cells with an unknown 4-neighbour, grouped into 8-connected
// clusters (cv::connectedComponentsWithStats); the places where driving reveals new map.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "robot/mapping/cell_map.hpp"

namespace ab {

struct FrontierCluster {
  std::vector<std::size_t> cells;  // cell indices, ascending
  Eigen::Vector2d centroid_m;      // mean of the cell centres
};

// 1 at frontier cells.
std::vector<std::uint8_t> frontierMask(const CellMap& map);

// Clusters of at least min_cells frontier cells, ordered by their lowest cell index.
std::vector<FrontierCluster> frontierClusters(const CellMap& map, int min_cells);

// Unknown cells whose centres lie within radius_m of (x_m, y_m): the information a sensor of
// that range could gain there (ignoring occlusion).
int unknownWithin(const CellMap& map, double x_m, double y_m, double radius_m);

}  // namespace ab
