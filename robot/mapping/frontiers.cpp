// Frontier extraction and clustering; see frontiers.hpp.
#include "robot/mapping/frontiers.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ab {

std::vector<std::uint8_t> frontierMask(const CellMap& map) {
  const GridGeometry& g = map.geometry;
  std::vector<std::uint8_t> mask(g.cells(), 0);
  const std::ptrdiff_t w = g.width;
  for (int iy = 0; iy < g.height; ++iy) {
    const Cell* row = map.cells.data() + iy * w;
    const bool inner_row = iy > 0 && iy + 1 < g.height;
    for (int ix = 0; ix < g.width; ++ix) {
      if (row[ix] != Cell::Free) continue;
      if (inner_row && ix > 0 && ix + 1 < g.width) {
        // All four neighbours on the grid: read them directly.
        const Cell* c = row + ix;
        mask[g.index(ix, iy)] = c[1] == Cell::Unknown || c[-1] == Cell::Unknown ||
                                        c[w] == Cell::Unknown || c[-w] == Cell::Unknown
                                    ? 1
                                    : 0;
        continue;
      }
      // Off-grid neighbours read Occupied, so the grid's border is never a frontier.
      const bool next_to_unknown =
          map.at(ix + 1, iy) == Cell::Unknown || map.at(ix - 1, iy) == Cell::Unknown ||
          map.at(ix, iy + 1) == Cell::Unknown || map.at(ix, iy - 1) == Cell::Unknown;
      mask[g.index(ix, iy)] = next_to_unknown ? 1 : 0;
    }
  }
  return mask;
}

std::vector<FrontierCluster> frontierClusters(const CellMap& map, int min_cells) {
  const GridGeometry& g = map.geometry;
  std::vector<std::uint8_t> mask = frontierMask(map);
  cv::Mat img(g.height, g.width, CV_8U, mask.data());
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(img, labels, stats, centroids, 8, CV_32S);
  // Label order follows the first pixel met in row-major scan, i.e. each cluster's lowest index.
  std::vector<FrontierCluster> clusters(static_cast<std::size_t>(std::max(0, n - 1)));
  const std::int32_t* lab = labels.ptr<std::int32_t>();
  for (std::size_t i = 0; i < g.cells(); ++i)
    if (lab[i] > 0) clusters[static_cast<std::size_t>(lab[i] - 1)].cells.push_back(i);
  std::vector<FrontierCluster> kept;
  for (FrontierCluster& c : clusters) {
    if (static_cast<int>(c.cells.size()) < min_cells) continue;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (std::size_t i : c.cells)
      sum += Eigen::Vector2d(g.centerX(static_cast<int>(i % g.width)),
                             g.centerY(static_cast<int>(i / g.width)));
    c.centroid_m = sum / static_cast<double>(c.cells.size());
    kept.push_back(std::move(c));
  }
  return kept;
}

int unknownWithin(const CellMap& map, double x_m, double y_m, double radius_m) {
  const GridGeometry& g = map.geometry;
  const int r = static_cast<int>(std::ceil(radius_m / g.resolution_m));
  const int cx = g.cellX(x_m), cy = g.cellY(y_m);
  int count = 0;
  for (int iy = std::max(0, cy - r); iy <= std::min(g.height - 1, cy + r); ++iy) {
    for (int ix = std::max(0, cx - r); ix <= std::min(g.width - 1, cx + r); ++ix) {
      const double dx = g.centerX(ix) - x_m, dy = g.centerY(iy) - y_m;
      if (dx * dx + dy * dy <= radius_m * radius_m && map.cells[g.index(ix, iy)] == Cell::Unknown)
        ++count;
    }
  }
  return count;
}

}  // namespace ab
