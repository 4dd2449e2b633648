// Pinhole projection and back-projection; see camera_model.hpp.
#include "robot/camera/camera_model.hpp"

#include <cmath>

namespace ab {

PinholeIntrinsics PinholeIntrinsics::fromParams(const CameraParams& params) {
  PinholeIntrinsics k;
  k.width_px = params.width_px;
  k.height_px = params.height_px;
  k.f_px = 0.5 * params.width_px / std::tan(0.5 * params.hfov_rad);
  k.cx_px = 0.5 * params.width_px;
  k.cy_px = 0.5 * params.height_px;
  return k;
}

std::optional<Eigen::Vector2d> projectPoint(const PinholeIntrinsics& k,
                                            const Eigen::Isometry3d& world_camera,
                                            const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = world_camera.inverse() * p;
  if (c.z() <= 1e-3) return std::nullopt;
  return Eigen::Vector2d(k.cx_px + k.f_px * c.x() / c.z(), k.cy_px + k.f_px * c.y() / c.z());
}

Eigen::Vector3d pixelRay(const PinholeIntrinsics& k, const Eigen::Isometry3d& world_camera,
                         double u_px, double v_px) {
  const Eigen::Vector3d c((u_px - k.cx_px) / k.f_px, (v_px - k.cy_px) / k.f_px, 1.0);
  return (world_camera.linear() * c).normalized();
}

}  // namespace ab
