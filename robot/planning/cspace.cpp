// Configuration space: inflation by OpenCV dilation with the exact square-to-square kernel, and
// the point and segment tests that the OMPL checkers and the visibility graph share.
#include "robot/planning/cspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace ab {

BinaryGrid inflateGrid(const BinaryGrid& obstacles, double radius_m) {
  const GridGeometry& g = obstacles.geometry;
  if (!(radius_m >= 0.0) || !(g.resolution_m > 0.0))
    throw std::invalid_argument("inflateGrid: radius must be >= 0 and resolution > 0");
  if (obstacles.occupied.size() != g.cells())
    throw std::invalid_argument("inflateGrid: occupancy size does not match the geometry");
  // Offsets (dx, dy) whose squares are closer than radius_m: the gap between the squares is
  // max(|d| - 1, 0) cells per axis.
  const int k = static_cast<int>(std::floor(radius_m / g.resolution_m)) + 1;
  cv::Mat kernel(2 * k + 1, 2 * k + 1, CV_8U, cv::Scalar(0));
  for (int dy = -k; dy <= k; ++dy)
    for (int dx = -k; dx <= k; ++dx) {
      const double gx = std::max(std::abs(dx) - 1, 0) * g.resolution_m;
      const double gy = std::max(std::abs(dy) - 1, 0) * g.resolution_m;
      if ((dx == 0 && dy == 0) || gx * gx + gy * gy < radius_m * radius_m)
        kernel.at<std::uint8_t>(dy + k, dx + k) = 1;
    }
  BinaryGrid out{g, std::vector<std::uint8_t>(g.cells(), 1)};
  if (g.cells() == 0) return out;
  const cv::Mat src(g.height, g.width, CV_8U, const_cast<std::uint8_t*>(obstacles.occupied.data()));
  cv::Mat dst(g.height, g.width, CV_8U, out.occupied.data());
  // Outside the grid is obstacle: a constant border of 1 dilates into the grid like any wall.
  cv::dilate(src, dst, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(1));
  for (std::uint8_t& c : out.occupied) c = c != 0 ? 1 : 0;
  return out;
}

bool pointFree(const BinaryGrid& cspace, const Eigen::Vector2d& q) {
  const GridGeometry& g = cspace.geometry;
  // Far outside: blocked (and keeps the int conversions below in range).
  if (!(q.x() > -1.0 && q.y() > -1.0 && q.x() < g.width + 1.0 && q.y() < g.height + 1.0))
    return false;
  const double fx = std::floor(q.x());
  const double fy = std::floor(q.y());
  const int ix = static_cast<int>(fx);
  const int iy = static_cast<int>(fy);
  for (int dx = q.x() == fx ? -1 : 0; dx <= 0; ++dx)
    for (int dy = q.y() == fy ? -1 : 0; dy <= 0; ++dy)
      if (!cspace.blocked(ix + dx, iy + dy)) return true;
  return false;
}

namespace {

// Parameters t in (0, 1) where a + t (b - a) crosses the integer lines of one axis, increasing.
class Crossings {
 public:
  Crossings(double a, double b) : a_(a), d_(b - a) {
    if (d_ > 0.0) {
      next_ = std::floor(a) + 1.0;
      step_ = 1.0;
    } else if (d_ < 0.0) {
      next_ = std::ceil(a) - 1.0;
      step_ = -1.0;
    }
  }
  // The next crossing parameter, or 1 when none is left before the end.
  double peek() const {
    if (step_ == 0.0) return 1.0;
    const double t = (next_ - a_) / d_;
    return t < 1.0 ? t : 1.0;
  }
  void pop() { next_ += step_; }

 private:
  double a_;
  double d_;
  double next_ = 0.0;
  double step_ = 0.0;
};

}  // namespace

bool segmentFree(const BinaryGrid& cspace, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 double* last_free_t) {
  auto fail = [&](double t) {
    if (last_free_t) *last_free_t = t;
    return false;
  };
  if (!pointFree(cspace, a)) return fail(0.0);
  const Eigen::Vector2d d = b - a;
  // Guard the crossing loop against non-finite or absurd input (outside is blocked anyway).
  if (!d.allFinite()) return fail(0.0);
  Crossings cx(a.x(), b.x());
  Crossings cy(a.y(), b.y());
  double prev = 0.0;
  while (prev < 1.0) {
    const double tx = cx.peek();
    const double ty = cy.peek();
    const double next = std::min(tx, ty);
    if (next > prev) {
      const double mid = 0.5 * (prev + next);
      if (!pointFree(cspace, a + mid * d)) return fail(prev);
    }
    if (tx <= next && tx < 1.0) cx.pop();
    if (ty <= next && ty < 1.0) cy.pop();
    prev = next;
  }
  if (!pointFree(cspace, b)) return fail(1.0);
  if (last_free_t) *last_free_t = 1.0;
  return true;
}

bool pointFreeWorld(const BinaryGrid& cspace, const Eigen::Vector2d& p_m) {
  return pointFree(cspace, toGrid(cspace.geometry, p_m));
}

bool segmentFreeWorld(const BinaryGrid& cspace, const Eigen::Vector2d& a_m,
                      const Eigen::Vector2d& b_m) {
  return segmentFree(cspace, toGrid(cspace.geometry, a_m), toGrid(cspace.geometry, b_m));
}

}  // namespace ab
