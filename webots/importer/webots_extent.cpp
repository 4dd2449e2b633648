// World-axis extents of transformed Webots primitives; see webots_extent.hpp.
#include "webots/importer/webots_extent.hpp"

#include <cmath>
#include <numbers>

namespace ab {
namespace {

constexpr double kVertical = 1.0 - 1e-6;
// A yaw this close to a multiple of a quarter turn is one: world-axis sizes, yaw 0.
constexpr double kQuarterTurnTolerance_rad = 1e-9;

std::optional<Footprint> boxFootprint(const Eigen::Matrix3d& linear, const Eigen::Vector3d& size) {
  for (int up = 0; up < 3; ++up) {
    const Eigen::Vector3d col = linear.col(up);
    if (col.norm() == 0.0 || std::abs(col.z()) < kVertical * col.norm()) continue;
    const int a = (up + 1) % 3, b = (up + 2) % 3;
    const Eigen::Vector3d ca = linear.col(a), cb = linear.col(b);
    Footprint f;
    f.size_x_m = size[a] * ca.norm();
    f.size_y_m = size[b] * cb.norm();
    // A box is the same after a half turn: yaw in (-pi/2, pi/2].
    double yaw = std::remainder(std::atan2(ca.y(), ca.x()), std::numbers::pi);
    if (yaw <= -std::numbers::pi / 2) yaw += std::numbers::pi;
    const double quarter = std::remainder(yaw, std::numbers::pi / 2);
    if (std::abs(quarter) < kQuarterTurnTolerance_rad) {
      if (std::abs(yaw) > std::numbers::pi / 4) std::swap(f.size_x_m, f.size_y_m);
      yaw = 0.0;
    }
    f.yaw_rad = yaw;
    return f;
  }
  return std::nullopt;
}

}  // namespace

void Extent::grow(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  if (empty_) {
    lo_ = lo;
    hi_ = hi;
    empty_ = false;
  } else {
    lo_ = lo_.cwiseMin(lo);
    hi_ = hi_.cwiseMax(hi);
  }
}

void Extent::addBox(const Eigen::Affine3d& pose, const Eigen::Vector3d& center,
                    const Eigen::Vector3d& size) {
  const Eigen::Vector3d c = pose * center;
  const Eigen::Vector3d half = 0.5 * (pose.linear().cwiseAbs() * size);
  grow(c - half, c + half);
  footprint_ = ++parts_ == 1 ? boxFootprint(pose.linear(), size) : std::nullopt;
}

void Extent::add(const Extent& other) {
  if (other.empty_) return;
  const bool was_empty = empty_;
  grow(other.lo_, other.hi_);
  parts_ += other.parts_;
  footprint_ = was_empty ? other.footprint_ : std::nullopt;
}

UpAxis upAxis(const Eigen::Matrix3d& rotation) {
  UpAxis best;
  double best_z = -1.0;
  for (int i = 0; i < 3; ++i) {
    const double z = rotation(2, i);
    if (std::abs(z) > best_z) {
      best_z = std::abs(z);
      best = {i, z >= 0.0 ? 1.0 : -1.0, std::abs(z) >= kVertical};
    }
  }
  return best;
}

}  // namespace ab
