// The TIAGo head chain as a product of rigid transforms; see head_kinematics.hpp.
#include "robot/camera/head_kinematics.hpp"

#include <numbers>

namespace ab {

HeadJoints headJoints(const CameraParams& params) {
  return {params.torso_lift_m, params.head_pan_rad, params.head_tilt_rad};
}

Eigen::Isometry3d cameraInWorld(const Pose2& base, const HeadJoints& joints,
                                const TiagoHeadChain& chain) {
  using Eigen::AngleAxisd;
  using Eigen::Translation3d;
  using Eigen::Vector3d;
  const Eigen::Isometry3d world_base = Translation3d(base.x_m, base.y_m, chain.base_link_height_m) *
                                       AngleAxisd(base.yaw_rad, Vector3d::UnitZ());
  const Eigen::Isometry3d base_head1 =
      Translation3d(chain.base_to_torso + chain.torso_to_lift +
                    Vector3d(0.0, 0.0, joints.torso_lift_m) + chain.lift_to_head1) *
      AngleAxisd(joints.pan_rad, Vector3d::UnitZ());
  // head_2 frame: rotate head_1 by +pi/2 about x (its y becomes head_1's z), then tilt about z.
  const Eigen::Isometry3d head1_head2 = Translation3d(chain.head1_to_head2) *
                                        AngleAxisd(std::numbers::pi / 2.0, Vector3d::UnitX()) *
                                        AngleAxisd(joints.tilt_rad, Vector3d::UnitZ());
  // Optical frame in head_2 axes: optical x (right) = head_2 z, y (down) = -head_2 y,
  // z (forward) = head_2 x.
  Eigen::Matrix3d optical;
  optical.col(0) = Vector3d::UnitZ();
  optical.col(1) = -Vector3d::UnitY();
  optical.col(2) = Vector3d::UnitX();
  Eigen::Isometry3d head2_camera = Eigen::Isometry3d::Identity();
  head2_camera.linear() = optical;
  head2_camera.translation() = chain.head2_to_camera;
  return world_base * base_head1 * head1_head2 * head2_camera;
}

}  // namespace ab
