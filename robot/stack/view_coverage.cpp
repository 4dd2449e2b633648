// The camera's coverage of the shelf fronts; see view_coverage.hpp.
#include "robot/stack/view_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "robot/stack/pregrasp.hpp"

namespace ab {
namespace {
// The head's pan axis ahead of base_link and the camera ahead of the pan axis (TIAGo URDF and
// robot/camera/head_kinematics.hpp), in the horizontal plane.
constexpr double kPanAxisAhead_m = 0.128;
constexpr double kCameraAheadOfPan_m = 0.107;
}  // namespace

ViewCoverage::ViewCoverage(const StorePlan& plan, const GridGeometry& geometry,
                           const CameraParams& camera, double range_m, double strip_depth_m)
    : half_fov_rad_(0.45 * camera.hfov_rad), range_m_(range_m) {
  // Only cells near a shelf unit can be on one: mark each unit's bounding square (its half
  // diagonal around the centre, one cell wider) first, so shelfUnitAt runs on those cells alone
  // rather than on the whole grid.
  std::vector<std::uint8_t> near_unit(geometry.cells(), 0);
  for (const ShelfUnit& u : plan.shelves) {
    const double r = 0.5 * std::hypot(u.size_m[0], u.size_m[1]) + geometry.resolution_m;
    const int x0 = std::max(0, geometry.cellX(u.center_m[0] - r));
    const int x1 = std::min(geometry.width - 1, geometry.cellX(u.center_m[0] + r));
    const int y0 = std::max(0, geometry.cellY(u.center_m[1] - r));
    const int y1 = std::min(geometry.height - 1, geometry.cellY(u.center_m[1] + r));
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) near_unit[geometry.index(ix, iy)] = 1;
  }
  for (int iy = 0; iy < geometry.height; ++iy)
    for (int ix = 0; ix < geometry.width; ++ix) {
      if (!near_unit[geometry.index(ix, iy)]) continue;
      const Eigen::Vector2d c(geometry.centerX(ix), geometry.centerY(iy));
      const ShelfUnit* unit = shelfUnitAt(plan, c.x(), c.y());
      if (!unit) continue;
      const ShelfFront f = shelfFront(*unit, c);
      if (f.depth_m <= strip_depth_m) cells_.push_back({geometry.index(ix, iy), c, f.normal});
    }
  seen_.assign(cells_.size(), 0);
  unseen_.resize(cells_.size());
  for (std::size_t i = 0; i < cells_.size(); ++i) unseen_[i] = i;
}

ViewCoverage::ViewRay ViewCoverage::viewFrom(const Pose2& base, double pan_rad) const {
  const double yaw = base.yaw_rad + pan_rad;
  const Eigen::Vector2d axis(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d cam = Eigen::Vector2d(base.x_m + kPanAxisAhead_m * std::cos(base.yaw_rad),
                                              base.y_m + kPanAxisAhead_m * std::sin(base.yaw_rad)) +
                              kCameraAheadOfPan_m * axis;
  return {cam, axis, std::cos(half_fov_rad_)};
}

bool ViewCoverage::inView(const ViewRay& ray, const StripCell& cell) const {
  const Eigen::Vector2d v = cell.center_m - ray.cam;
  // Most cells are far out of range: a square clearly above the range's says so without a root.
  const double d2 = v.squaredNorm();
  if (d2 > range_m_ * range_m_ * (1.0 + 1e-9)) return false;
  const double d = std::sqrt(d2);
  return !(d > range_m_ || d < 1e-9 || v.dot(cell.normal) >= 0.0) &&
         !(v.dot(ray.axis) < ray.cos_half * d);
}

void ViewCoverage::observe(const Pose2& base, double pan_rad) {
  const ViewRay ray = viewFrom(base, pan_rad);
  // Only the cells not seen yet are tested; those seen now leave the list (in order).
  std::size_t kept = 0;
  for (const std::size_t i : unseen_) {
    if (inView(ray, cells_[i]))
      seen_[i] = 1;
    else
      unseen_[kept++] = i;
  }
  unseen_.resize(kept);
}

bool ViewCoverage::wouldSee(const Pose2& base, double pan_rad) const {
  const ViewRay ray = viewFrom(base, pan_rad);
  return std::any_of(unseen_.begin(), unseen_.end(),
                     [&](std::size_t i) { return inView(ray, cells_[i]); });
}

CellMap ViewCoverage::explorationMap(const CellMap& lidar) const {
  CellMap m = lidar;
  for (std::size_t i = 0; i < cells_.size(); ++i)
    if (!seen_[i]) m.cells[cells_[i].index] = Cell::Unknown;
  return m;
}

double ViewCoverage::coverage() const {
  return cells_.empty() ? 1.0
                        : static_cast<double>(cells_.size() - unseen_.size()) /
                              static_cast<double>(cells_.size());
}

}  // namespace ab
