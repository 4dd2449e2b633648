// Forward kinematics and the grasp-point Jacobian; see arm_kinematics.hpp.
#include "robot/arm/arm_kinematics.hpp"

namespace ab {

ArmFrames forwardKinematics(const ArmModel& model, const JointVector& q) {
  ArmFrames f;
  Eigen::Isometry3d parent = model.base_to_torso;
  for (int i = 0; i < kArmJointCount; ++i) {
    const JointSpec& j = model.joints[i];
    Eigen::Isometry3d t = parent * j.origin;
    if (j.prismatic) {
      t.translate(q[i] * j.axis);
    } else {
      t.rotate(Eigen::AngleAxisd(q[i], j.axis));
    }
    f.link[i] = t;
    parent = t;
    // arm_1 hangs from the fixed arm mount on the torso lift link.
    if (i == 0) {
      f.arm_mount = t * model.lift_to_arm_mount;
      parent = f.arm_mount;
    }
  }
  f.front = f.link[kArmJointCount - 1] * model.arm7_to_front;
  f.grasp = f.front;
  f.grasp.translate(model.grasp_in_front_m);
  return f;
}

GraspJacobian graspJacobian(const ArmModel& model, const ArmFrames& frames) {
  GraspJacobian jac;
  const Eigen::Vector3d p = frames.grasp.translation();
  for (int i = 0; i < kArmJointCount; ++i) {
    const Eigen::Vector3d axis = frames.link[i].linear() * model.joints[i].axis;
    if (model.joints[i].prismatic) {
      jac.col(i) << axis, Eigen::Vector3d::Zero();
    } else {
      jac.col(i) << axis.cross(p - frames.link[i].translation()), axis;
    }
  }
  return jac;
}

}  // namespace ab
