// The store's solids near a base pose, in base_link; see arm_obstacles.hpp.
#include "robot/stack/arm_obstacles.hpp"

namespace ab {

std::vector<SolidBox> solidsNearBase(const std::vector<SolidBox>& world_solids, const Pose2& base,
                                     double base_height_m, double reach_m, double margin_m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(base.x_m, base.y_m, base_height_m));
  t.rotate(Eigen::AngleAxisd(base.yaw_rad, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d o = t.translation();
  const Eigen::AlignedBox3d reach(o - Eigen::Vector3d(reach_m, reach_m, 1.0),
                                  o + Eigen::Vector3d(reach_m, reach_m, 2.5));
  const Eigen::Isometry3d to_base = t.inverse();
  // The plan's solids stand upright (turned about z only): their own x and y are horizontal.
  const Eigen::Vector3d grow(margin_m, margin_m, 0.0);
  std::vector<SolidBox> out;
  for (const SolidBox& b : world_solids)
    if (b.bounds.intersects(reach)) out.push_back(makeSolidBox(to_base * b.pose, b.half_m + grow));
  return out;
}

}  // namespace ab
