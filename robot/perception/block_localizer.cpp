// Ray / shelf-board-plane intersection; see block_localizer.hpp.
#include "robot/perception/block_localizer.hpp"

#include <cmath>
#include <limits>

namespace ab {

BlockLocalizer::BlockLocalizer(const StorePlan& plan, const CameraParams& camera,
                               const PerceptionParams& params)
    : k_(PinholeIntrinsics::fromParams(camera)), max_range_m_(params.max_range_m) {
  for (const ShelfUnit& u : plan.shelves) {
    for (const double board : u.board_heights_m) {
      levels_.push_back({{u.center_m[0], u.center_m[1]},
                         std::cos(u.yaw_rad),
                         std::sin(u.yaw_rad),
                         {0.5 * u.size_m[0], 0.5 * u.size_m[1]},
                         board + 0.5 * params.block_size_m});
    }
  }
}

std::optional<BlockSighting> BlockLocalizer::locate(const Pose2& believed_base,
                                                    const HeadJoints& joints, double u_px,
                                                    double v_px) const {
  const Eigen::Isometry3d cam = cameraInWorld(believed_base, joints);
  const Eigen::Vector3d o = cam.translation();
  const Eigen::Vector3d d = pixelRay(k_, cam, u_px, v_px);
  if (std::abs(d.z()) < 1e-9) return std::nullopt;
  double best = std::numeric_limits<double>::infinity();
  for (const Level& l : levels_) {
    const double t = (l.z_m - o.z()) / d.z();
    if (t <= 0.0 || t >= best || t > max_range_m_) continue;
    const Eigen::Vector3d p = o + t * d;
    // The point in the unit's own frame must lie within its footprint.
    const double dx = p.x() - l.center.x(), dy = p.y() - l.center.y();
    const double lx = l.cos_yaw * dx + l.sin_yaw * dy, ly = -l.sin_yaw * dx + l.cos_yaw * dy;
    if (std::abs(lx) <= l.half_size.x() && std::abs(ly) <= l.half_size.y()) best = t;
  }
  if (!std::isfinite(best)) return std::nullopt;
  return BlockSighting{o + best * d, best};
}

}  // namespace ab
