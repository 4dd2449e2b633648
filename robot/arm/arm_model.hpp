// The TIAGo Steel arm as data: the joint chain base_link → torso lift → arm_1..arm_7 → gripper,
// with origins, axes and limits taken from the Webots TIAGo URDF, plus the grasp point.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "robot/api/arm_io.hpp"

namespace ab {

using JointVector = Eigen::Matrix<double, kArmJointCount, 1>;  // [0] torso (m), [1..7] arm (rad)

// One URDF joint: child frame = parent · Trans(xyz) · RPY(rpy) · motion(axis, q).
struct JointSpec {
  std::string name;
  Eigen::Vector3d xyz_m;
  Eigen::Vector3d rpy_rad;  // URDF fixed-axis roll, pitch, yaw: R = Rz(y) Ry(p) Rx(r)
  Eigen::Vector3d axis;     // unit (the URDF's axes are normalised when the model is built)
  double lower = 0.0;       // m or rad
  double upper = 0.0;
  double velocity = 0.0;  // m/s or rad/s
  bool prismatic = false;
  // urdfOrigin(xyz_m, rpy_rad), computed once: forward kinematics runs thousands of times per
  // grasp and would otherwise rebuild the same rotation each time.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

struct ArmModel {
  Eigen::Isometry3d base_to_torso;      // base_link → Torso (fixed joint)
  Eigen::Isometry3d lift_to_arm_mount;  // torso_lift_link → "TIAGo front arm_11367" (fixed)
  std::array<JointSpec, kArmJointCount> joints;  // torso_lift_joint, arm_1_joint..arm_7_joint
  Eigen::Isometry3d arm7_to_front;  // arm_7_link → wrist_ft_tool_link → front (both fixed)
  // The grasp point, in the gripper's `front` frame: on the fingers' closing axis (front x,
  // midway between the two fingers) at the middle of the finger plates' length (the finger
  // boxes are centred 0.1741 m along −z of front, 0.0898 m long). The fingers point along −z
  // of front (the approach direction) and close along ±x.
  Eigen::Vector3d grasp_in_front_m{0.0, 0.0, -0.1741};
  double finger_tip_z_m = -0.2190;        // front frame: end of the finger plates
  double finger_inner_offset_m = 0.0002;  // finger joint value 0 leaves this gap per side
  double finger_max_m = 0.045;            // per finger
  double finger_speed_m_s = 0.05;         // URDF gripper_*_finger_joint velocity
  double base_height_m = 0.0985;          // base_link above the floor (the wheel axle)

  JointVector lower() const;
  JointVector upper() const;
  JointVector velocity() const;
};

// Trans(xyz) · Rz(yaw) Ry(pitch) Rx(roll), the URDF <origin> transform.
Eigen::Isometry3d urdfOrigin(const Eigen::Vector3d& xyz_m, const Eigen::Vector3d& rpy_rad);

// The TIAGo Steel arm of the Webots model (its URDF export).
ArmModel tiagoSteelArm();

JointVector toJointVector(const ArmJointArray& a);
ArmJointArray toJointArray(const JointVector& q);

}  // namespace ab
