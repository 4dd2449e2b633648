// Distance fields of occupancy grids and of the store plan's boxes; see likelihood_field.hpp.
#include "robot/mapping/likelihood_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace ab {
namespace {

// Exact Euclidean distance (in cells) from every cell centre to the nearest centre of a cell
// where `target` holds (DIST_MASK_PRECISE is Felzenszwalb's exact algorithm). Without any target
// cell every cell reads a huge value.
cv::Mat cellDistances(const BinaryGrid& map, bool target) {
  const GridGeometry& g = map.geometry;
  cv::Mat src(g.height, g.width, CV_8U);
  for (std::size_t i = 0; i < g.cells(); ++i)
    src.data[i] = (map.occupied[i] != 0) == target ? 0 : 255;
  cv::Mat dist;
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return dist;
}

// The obstacle cells with a free 4-neighbour. A solid raster read with CellCentres would
// otherwise read distance 0 everywhere inside a shelf, and a particle pushed forward, its beam
// ends sunk into the shelf, would score as well as the true pose.
BinaryGrid surfaceCells(const BinaryGrid& map) {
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

// A box of the plan in the form the distance queries need.
struct Box {
  double cx, cy, c, s, hu, hv;  // centre, cos and sin of yaw, half sizes along its own axes

  Box(const Vec2& center_m, const Vec2& size_m, double yaw_rad)
      : cx(center_m[0]),
        cy(center_m[1]),
        c(std::cos(yaw_rad)),
        s(std::sin(yaw_rad)),
        hu(0.5 * size_m[0]),
        hv(0.5 * size_m[1]) {}
  double u(double x, double y) const { return c * (x - cx) + s * (y - cy); }
  double v(double x, double y) const { return -s * (x - cx) + c * (y - cy); }
  // Signed distance from (x, y) to the box: negative inside.
  double distance(double x, double y) const {
    const double qu = std::abs(u(x, y)) - hu, qv = std::abs(v(x, y)) - hv;
    const double outside = std::hypot(std::max(qu, 0.0), std::max(qv, 0.0));
    return outside > 0.0 ? outside : std::max(qu, qv);
  }
};

std::vector<Box> planBoxes(const StorePlan& plan) {
  std::vector<Box> boxes;
  for (const BoxObstacle& b : plan.walls) boxes.emplace_back(b.center_m, b.size_m, b.yaw_rad);
  for (const BoxObstacle& b : plan.tables) boxes.emplace_back(b.center_m, b.size_m, b.yaw_rad);
  for (const ShelfUnit& u : plan.shelves) boxes.emplace_back(u.center_m, u.size_m, u.yaw_rad);
  return boxes;
}

bool insideAny(const std::vector<Box>& boxes, double x, double y) {
  return std::any_of(boxes.begin(), boxes.end(),
                     [&](const Box& b) { return b.distance(x, y) < 0.0; });
}

// Distance from a point inside the union of the boxes to the nearest point of a box face that
// borders free space: for each box holding the point, the foot of the perpendicular on each
// face counts when a point just beyond it is in no box. So the face where two shelf units
// stand back to back is not a surface. +inf when no such face is found.
double surfaceDepth(const std::vector<Box>& boxes, double x, double y) {
  constexpr double kBeyond_m = 1e-6;
  double best = std::numeric_limits<double>::infinity();
  for (const Box& b : boxes) {
    if (b.distance(x, y) >= 0.0) continue;
    const double u = b.u(x, y), v = b.v(x, y);
    // The feet (box frame) with their outward normals.
    const double feet[4][4] = {
        {b.hu, v, 1, 0}, {-b.hu, v, -1, 0}, {u, b.hv, 0, 1}, {u, -b.hv, 0, -1}};
    for (const auto& f : feet) {
      const double depth = std::hypot(f[0] - u, f[1] - v);
      const double bu = f[0] + kBeyond_m * f[2], bv = f[1] + kBeyond_m * f[3];
      if (depth < best && !insideAny(boxes, b.cx + b.c * bu - b.s * bv, b.cy + b.s * bu + b.c * bv))
        best = depth;
    }
  }
  return best;
}

}  // namespace

LikelihoodField::LikelihoodField(const GridGeometry& geometry, double max_dist_m, bool is_signed)
    : geometry_(geometry),
      max_dist_m_(static_cast<float>(max_dist_m)),
      inv_resolution_(1.0 / geometry.resolution_m),
      samples_(static_cast<std::size_t>(geometry.width + 2) * (geometry.height + 2),
               static_cast<float>(max_dist_m)),
      stride_(geometry.width + 2),
      signed_(is_signed) {}

void LikelihoodField::setSample(int ix, int iy, double d_m) {
  const double m = max_dist_m_;
  samples_[static_cast<std::size_t>(iy + 1) * stride_ + (ix + 1)] =
      static_cast<float>(std::clamp(d_m, -m, m));
}

LikelihoodField::LikelihoodField(const BinaryGrid& map, double max_dist_m, ObstacleSurface surface)
    : LikelihoodField(map.geometry, max_dist_m, surface == ObstacleSurface::CellEdges) {
  const GridGeometry& g = geometry_;
  const double res = g.resolution_m;
  const cv::Mat to_obstacle = cellDistances(signed_ ? map : surfaceCells(map), true);
  // Only the edges' signed distance needs the depth of obstacle cells below their surface.
  const cv::Mat to_free = signed_ ? cellDistances(map, false) : cv::Mat();
  for (int iy = 0; iy < g.height; ++iy) {
    for (int ix = 0; ix < g.width; ++ix) {
      const std::size_t i = g.index(ix, iy);
      double d = to_obstacle.ptr<float>()[i] * res;
      if (signed_) {
        // A free cell centre lies half a cell beyond the edge of its nearest obstacle cell (exact
        // beside a straight surface); an obstacle cell centre half a cell below its edge.
        d = map.occupied[i] != 0 ? -(to_free.ptr<float>()[i] - 0.5) * res : d - 0.5 * res;
      }
      setSample(ix, iy, d);
    }
  }
}

LikelihoodField::LikelihoodField(const StorePlan& plan, const GridGeometry& geometry, double max_dist_m)
    : LikelihoodField(geometry, max_dist_m, true) {
  const GridGeometry& g = geometry_;
  const std::vector<Box> boxes = planBoxes(plan);
  std::vector<double> nearest(g.cells(), max_dist_m);
  for (const Box& b : boxes) {
    // Only the cells within max_dist_m of the box can read less than max_dist_m.
    const double ex = std::abs(b.c) * b.hu + std::abs(b.s) * b.hv + max_dist_m;
    const double ey = std::abs(b.s) * b.hu + std::abs(b.c) * b.hv + max_dist_m;
    const int ix0 = std::max(0, g.cellX(b.cx - ex)),
              ix1 = std::min(g.width - 1, g.cellX(b.cx + ex));
    const int iy0 = std::max(0, g.cellY(b.cy - ey)),
              iy1 = std::min(g.height - 1, g.cellY(b.cy + ey));
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) {
        double& d = nearest[g.index(ix, iy)];
        d = std::min(d, b.distance(g.centerX(ix), g.centerY(iy)));
      }
  }
  BinaryGrid inside{g, std::vector<std::uint8_t>(g.cells())};
  for (std::size_t i = 0; i < g.cells(); ++i) inside.occupied[i] = nearest[i] < 0.0 ? 1 : 0;
  const cv::Mat to_free = cellDistances(inside, false);
  // Inside, the exact depth matters where the field crosses zero, within a few cells of a
  // surface; deeper the raster's depth (half a cell at worst) is as good and much cheaper.
  constexpr float kExactBand_cells = 3.0f;
  for (int iy = 0; iy < g.height; ++iy)
    for (int ix = 0; ix < g.width; ++ix) {
      const std::size_t i = g.index(ix, iy);
      double d = nearest[i];
      if (d < 0.0) {
        const float cells = to_free.ptr<float>()[i];
        const double exact = cells <= kExactBand_cells
                                 ? surfaceDepth(boxes, g.centerX(ix), g.centerY(iy))
                                 : std::numeric_limits<double>::infinity();
        d = -(std::isfinite(exact) ? exact : (cells - 0.5) * g.resolution_m);
      }
      setSample(ix, iy, d);
    }
}

LikelihoodField::LikelihoodField(const CellMap& map, double max_dist_m)
    : LikelihoodField(unknownAsFree(map), max_dist_m, ObstacleSurface::CellCentres) {
  observed_ = observedMask(map);
}

bool LikelihoodField::known(double x_m, double y_m) const {
  const int ix = geometry_.cellX(x_m), iy = geometry_.cellY(y_m);
  if (!geometry_.contains(ix, iy)) return false;
  return observed_.empty() || observed_[geometry_.index(ix, iy)] != 0;
}

double LikelihoodField::distance_m(double x_m, double y_m) const {
  const GridGeometry& g = geometry_;
  // Position in units of cells from the centre of the border sample before cell 0; on the grid it
  // is >= 0.5, so truncation is floor.
  const double fx = (x_m - g.origin_x_m) * inv_resolution_ + 0.5;
  const double fy = (y_m - g.origin_y_m) * inv_resolution_ + 0.5;
  if (!(fx >= 0.5 && fy >= 0.5 && fx < g.width + 0.5 && fy < g.height + 0.5)) return max_dist_m_;
  const int bx = static_cast<int>(fx), by = static_cast<int>(fy);
  const double tx = fx - bx, ty = fy - by;
  const float* s = &samples_[static_cast<std::size_t>(by) * stride_ + bx];
  const double lower = s[0] + tx * (s[1] - s[0]);
  const double upper = s[stride_] + tx * (s[stride_ + 1] - s[stride_]);
  const double d = lower + ty * (upper - lower);
  return signed_ ? std::abs(d) : d;
}

BinaryGrid inflate(const BinaryGrid& map, double radius_m) {
  const GridGeometry& g = map.geometry;
  BinaryGrid out;
  out.geometry = g;
  out.occupied.assign(map.occupied.size(), 0);
  const double r_cells = radius_m / g.resolution_m;
  if (!(r_cells >= 0.0) || g.cells() == 0) return out;  // no distance is within a negative radius
  // A cell is within r_cells of an obstacle cell exactly when an obstacle cell lies at one of
  // the offsets whose distance is within r_cells: dilation by that disk is the threshold of the
  // distance transform (the distance of a pixel to its nearest obstacle is the least over the
  // obstacles, and the threshold is monotonic), at a quarter of its cost for the exploration
  // radii. The disk's distances come from the transform itself (of one obstacle pixel), so
  // rounding at its rim is the transform's. Wide disks cost more than the transform: those
  // threshold it.
  const int k = static_cast<int>(std::floor(r_cells)) + 1;
  constexpr int kMaxDiskRadius_cells = 24;
  if (k > kMaxDiskRadius_cells) {
    const cv::Mat d = cellDistances(map, true);
    const float* p = d.ptr<float>();
    for (std::size_t i = 0; i < out.occupied.size(); ++i) out.occupied[i] = p[i] <= r_cells ? 1 : 0;
    return out;
  }
  cv::Mat point(2 * k + 1, 2 * k + 1, CV_8U, cv::Scalar(255));
  point.at<std::uint8_t>(k, k) = 0;
  cv::Mat point_distance;
  cv::distanceTransform(point, point_distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  cv::Mat disk(2 * k + 1, 2 * k + 1, CV_8U);
  for (int y = 0; y <= 2 * k; ++y)
    for (int x = 0; x <= 2 * k; ++x)
      disk.at<std::uint8_t>(y, x) = point_distance.at<float>(y, x) <= r_cells ? 1 : 0;
  cv::Mat src(g.height, g.width, CV_8U);
  for (std::size_t i = 0; i < g.cells(); ++i) src.data[i] = map.occupied[i] != 0 ? 1 : 0;
  // Off-grid cells are no obstacles (dilate's default border, as for the transform).
  cv::Mat dst(g.height, g.width, CV_8U, out.occupied.data());
  cv::dilate(src, dst, disk);
  return out;
}

}  // namespace ab
