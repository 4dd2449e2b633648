// The camera's coverage of the shelf fronts; see view_coverage.hpp.
#include "core/stack/view_coverage.hpp"

#include <cmath>

#include "core/stack/pregrasp.hpp"

namespace ab {
namespace {
// The head's pan axis ahead of base_link and the camera ahead of the pan axis (TIAGo URDF and
// core/camera/head_kinematics.hpp), in the horizontal plane.
constexpr double kPanAxisAhead_m = 0.128;
constexpr double kCameraAheadOfPan_m = 0.107;
}  // namespace

ViewCoverage::ViewCoverage(const World& plan, const GridGeometry& geometry,
                           const CameraParams& camera, double range_m, double strip_depth_m)
    : half_fov_rad_(0.45 * camera.hfov_rad), range_m_(range_m) {
  for (int iy = 0; iy < geometry.height; ++iy)
    for (int ix = 0; ix < geometry.width; ++ix) {
      const Eigen::Vector2d c(geometry.centerX(ix), geometry.centerY(iy));
      const ShelfUnit* unit = shelfUnitAt(plan, c.x(), c.y());
      if (!unit) continue;
      const ShelfFront f = shelfFront(*unit, c);
      if (f.depth_m <= strip_depth_m) cells_.push_back({geometry.index(ix, iy), c, f.normal});
    }
  seen_.assign(cells_.size(), 0);
}

void ViewCoverage::observe(const Pose2& base, double pan_rad) {
  const double yaw = base.yaw_rad + pan_rad;
  const Eigen::Vector2d axis(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d cam = Eigen::Vector2d(base.x_m + kPanAxisAhead_m * std::cos(base.yaw_rad),
                                              base.y_m + kPanAxisAhead_m * std::sin(base.yaw_rad)) +
                              kCameraAheadOfPan_m * axis;
  const double cos_half = std::cos(half_fov_rad_);
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    if (seen_[i]) continue;
    const Eigen::Vector2d v = cells_[i].center_m - cam;
    const double d = v.norm();
    if (d > range_m_ || d < 1e-9 || v.dot(cells_[i].normal) >= 0.0) continue;
    if (v.dot(axis) < cos_half * d) continue;
    seen_[i] = 1;
    ++seen_count_;
  }
}

CellMap ViewCoverage::explorationMap(const CellMap& lidar) const {
  CellMap m = lidar;
  for (std::size_t i = 0; i < cells_.size(); ++i)
    if (!seen_[i]) m.cells[cells_[i].index] = Cell::Unknown;
  return m;
}

double ViewCoverage::coverage() const {
  return cells_.empty() ? 1.0
                        : static_cast<double>(seen_count_) / static_cast<double>(cells_.size());
}

}  // namespace ab
