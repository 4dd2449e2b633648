// Distance transforms of occupancy grids; see likelihood_field.hpp.
#include "core/mapping/likelihood_field.hpp"

#include <algorithm>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace ab {
namespace {

// Exact Euclidean distance (in cells) from every cell to the nearest obstacle cell
// (DIST_MASK_PRECISE is Felzenszwalb's exact algorithm). A map without obstacles reads a huge
// value everywhere.
cv::Mat cellDistances(const BinaryGrid& map) {
  const GridGeometry& g = map.geometry;
  cv::Mat src(g.height, g.width, CV_8U);
  for (std::size_t i = 0; i < g.cells(); ++i) src.data[i] = map.occupied[i] ? 0 : 255;
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return dist;
}

// The obstacle cells with a free 4-neighbour. A solid raster (the true map) would otherwise read
// distance 0 everywhere inside a shelf, and a particle pushed forward, its beam ends sunk into
// the shelf, would score as well as the true pose.
BinaryGrid surface(const BinaryGrid& map) {
  const GridGeometry& g = map.geometry;
  cv::Mat occ(g.height, g.width, CV_8U, const_cast<std::uint8_t*>(map.occupied.data()));
  cv::Mat interior;
  // Off-grid cells count as obstacles (erode's default border), as BinaryGrid::blocked says.
  cv::erode(occ, interior, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)));
  BinaryGrid out = map;
  for (std::size_t i = 0; i < g.cells(); ++i)
    out.occupied[i] = map.occupied[i] != 0 && interior.data[i] == 0 ? 1 : 0;
  return out;
}

}  // namespace

LikelihoodField::LikelihoodField(const BinaryGrid& map, double max_dist_m)
    : geometry_(map.geometry), max_dist_m_(max_dist_m), dist_m_(map.geometry.cells()) {
  const cv::Mat d = cellDistances(surface(map));
  const float* p = d.ptr<float>();
  for (std::size_t i = 0; i < dist_m_.size(); ++i)
    dist_m_[i] = static_cast<float>(std::min<double>(p[i] * geometry_.resolution_m, max_dist_m));
}

double LikelihoodField::distance_m(double x_m, double y_m) const {
  const int ix = geometry_.cellX(x_m), iy = geometry_.cellY(y_m);
  if (!geometry_.contains(ix, iy)) return max_dist_m_;
  return dist_m_[geometry_.index(ix, iy)];
}

BinaryGrid inflate(const BinaryGrid& map, double radius_m) {
  BinaryGrid out;
  out.geometry = map.geometry;
  out.occupied.resize(map.occupied.size());
  const cv::Mat d = cellDistances(map);
  const float* p = d.ptr<float>();
  const double r_cells = radius_m / map.geometry.resolution_m;
  for (std::size_t i = 0; i < out.occupied.size(); ++i) out.occupied[i] = p[i] <= r_cells ? 1 : 0;
  return out;
}

}  // namespace ab
