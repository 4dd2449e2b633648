// Where the head camera is: the TIAGo joint chain base_link → Torso → torso_lift_joint →
// head_1_joint (pan) → head_2_joint (tilt) → camera, with the numbers of the Webots TIAGo URDF
// (Webots' TIAGo Steel URDF export) written down as data.
#pragma once

#include <Eigen/Geometry>

#include "robot/api/camera_params.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

// Joint values the stack commands: torso lift (prismatic, 0..0.35 m), head pan and tilt.
struct HeadJoints {
  double torso_lift_m = 0.35;
  double pan_rad = 0.0;   // head_1_joint, positive turns left
  double tilt_rad = 0.0;  // head_2_joint, negative looks down
};

// The scenario's configured head pose (robot.sensors.camera.torso_lift_m / head_*_rad).
HeadJoints headJoints(const CameraParams& params);

// URDF joint origins (metres, in the parent link frame).
struct TiagoHeadChain {
  double base_link_height_m = 0.0985;  // base_link sits on the wheel axle: wheel radius
  Eigen::Vector3d base_to_torso{-0.054, 0.0, 0.193};  // base_link_Torso_joint
  Eigen::Vector3d torso_to_lift{0.0, 0.0, 0.6};       // torso_lift_joint at zero lift
  Eigen::Vector3d lift_to_head1{0.182, 0.0, 0.0};     // head_1_joint
  Eigen::Vector3d head1_to_head2{0.005, 0.0, 0.098};  // head_2_joint, rpy (pi/2, 0, 0)
  // The URDF has no camera link; the Webots head camera sits at the front of the head shell.
  // head_2_link axes: x forward, y up (head_1 z), z to the right. Estimate from the head's
  // visual geometry (its front face ~0.1 m ahead, eye level ~0.08 m above the tilt axis).
  Eigen::Vector3d head2_to_camera{0.107, 0.0802, 0.0};
};

// The camera's optical frame in the world (x right, y down, z along the optical axis), for the
// base at `base` (world frame, on the floor) and the given joints. head_2_joint's URDF rpy
// 1.5708 with axis (0, 3.67e-6, 1) is exactly a rotation about head_1's -y axis, used here.
Eigen::Isometry3d cameraInWorld(const Pose2& base, const HeadJoints& joints,
                                const TiagoHeadChain& chain = {});

}  // namespace ab
