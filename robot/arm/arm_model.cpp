// The TIAGo Steel arm data, copied from Webots' TIAGo Steel URDF export.
#include "robot/arm/arm_model.hpp"

namespace ab {

Eigen::Isometry3d urdfOrigin(const Eigen::Vector3d& xyz_m, const Eigen::Vector3d& rpy_rad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(xyz_m);
  t.rotate(Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()));
  return t;
}

namespace {

JointSpec joint(std::string name, Eigen::Vector3d xyz, Eigen::Vector3d rpy, Eigen::Vector3d axis,
                double lower, double upper, double velocity, bool prismatic = false) {
  JointSpec j{std::move(name), xyz, rpy, axis.normalized(), lower, upper, velocity, prismatic};
  j.origin = urdfOrigin(xyz, rpy);
  return j;
}

}  // namespace

ArmModel tiagoSteelArm() {
  using V = Eigen::Vector3d;
  ArmModel m;
  m.base_to_torso = urdfOrigin(V(-0.054, 0, 0.193), V(0, 0, 0));
  m.lift_to_arm_mount = urdfOrigin(V(-0.037, 0.0388, 0.0224), V(0, 0, -1.5708));
  m.joints = {
      joint("torso_lift_joint", V(0, 0, 0.6), V(0, 0, 0), V(0, 0, 1), 0.0, 0.35, 0.07, true),
      joint("arm_1_joint", V(0.025, 0.194, -0.16), V(0, 0, 0), V(0, 0, 1), 0.07, 2.68, 1.95),
      joint("arm_2_joint", V(0.1251, 0.0195, -0.042), V(1.5708, 0, 0), V(0, 3.6732051e-06, 1), -1.5,
            1.02, 1.95),
      joint("arm_3_joint", V(0.0895, 5.5098077e-09, -1.0118208e-14),
            V(-1.5708915, 9.5201074e-05, 1.5707183), V(-7.801315e-05, -9.5201074e-05, 1), -3.46,
            1.5, 2.35),
      joint("arm_4_joint", V(-0.02000018, -0.027000219, -0.2197), V(2.356193, -1.5707923, 2.356193),
            V(2.8276386e-06, -2.8276306e-06, 1), -0.32, 2.29, 2.35),
      joint("arm_5_joint", V(-0.162, 0.02, 0.027), V(3.1415927, -1.5707927, 3.1415927),
            V(3.6732051e-06, 0, 1), -2.07, 2.07, 1.95),
      joint("arm_6_joint", V(0, 0, 0.15), V(2.356193, -1.5707923, 2.356193),
            V(2.8276386e-06, -2.8276306e-06, 1), -1.39, 1.39, 1.76),
      joint("arm_7_joint", V(0, 0, 0), V(1.5707991, -2.8276386e-06, 1.5707991),
            V(-2.8276306e-06, 2.8276386e-06, 1), -2.07, 2.07, 1.76),
  };
  m.arm7_to_front =
      urdfOrigin(V(-1.5551969e-07, 1.5552013e-07, 0.067725), V(2.356193, -1.5707923, 2.356193)) *
      urdfOrigin(V(0.016, -5.877128e-08, 0), V(-2.356193, 1.5707923, 0.78539306));
  return m;
}

JointVector ArmModel::lower() const {
  JointVector v;
  for (int i = 0; i < kArmJointCount; ++i) v[i] = joints[i].lower;
  return v;
}

JointVector ArmModel::upper() const {
  JointVector v;
  for (int i = 0; i < kArmJointCount; ++i) v[i] = joints[i].upper;
  return v;
}

JointVector ArmModel::velocity() const {
  JointVector v;
  for (int i = 0; i < kArmJointCount; ++i) v[i] = joints[i].velocity;
  return v;
}

JointVector toJointVector(const ArmJointArray& a) {
  return Eigen::Map<const JointVector>(a.data());
}

ArmJointArray toJointArray(const JointVector& q) {
  ArmJointArray a{};
  Eigen::Map<JointVector>(a.data()) = q;
  return a;
}

}  // namespace ab
