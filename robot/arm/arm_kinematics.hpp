// Forward kinematics of the TIAGo arm (every link frame, the gripper and its grasp point in
// base_link) and the analytic geometric Jacobian of the grasp point.
#pragma once

#include "robot/arm/arm_model.hpp"

namespace ab {

struct ArmFrames {
  // The child link of each joint, in base_link: torso_lift_link, arm_1 link, arm_2_link ..
  // arm_7_link. Each frame's origin lies on its joint's axis.
  std::array<Eigen::Isometry3d, kArmJointCount> link;
  Eigen::Isometry3d arm_mount;  // "TIAGo front arm_11367", where arm_1's origin is given
  Eigen::Isometry3d front;      // the gripper's frame
  Eigen::Isometry3d grasp;      // `front` moved to the grasp point (same orientation)
};

ArmFrames forwardKinematics(const ArmModel& model, const JointVector& q);

// Rows 0..2: linear velocity of the grasp point; rows 3..5: angular velocity of the gripper;
// both in base_link, per unit joint rate (columns in JointVector order).
using GraspJacobian = Eigen::Matrix<double, 6, kArmJointCount>;
GraspJacobian graspJacobian(const ArmModel& model, const ArmFrames& frames);

// The gripper's approach direction (the way the fingers point: −z of front) in base_link.
inline Eigen::Vector3d approachAxis(const ArmFrames& f) { return -f.front.linear().col(2); }
// The fingers' closing axis (x of front) in base_link.
inline Eigen::Vector3d fingerAxis(const ArmFrames& f) { return f.front.linear().col(0); }

}  // namespace ab
