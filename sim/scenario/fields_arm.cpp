// The arm section of the schema (ArmParams): the arm software's keys arm.* and the simulated
// world's arm rules arm.physics.*.
#include "robot/arm/grasp_machine.hpp"
#include "sim/scenario/fields.hpp"

namespace ab {
namespace {

std::vector<std::string> strategyNames() {
  std::vector<std::string> names;
  for (const ArmStrategyInfo& s : armStrategies()) names.emplace_back(s.name);
  return names;
}

}  // namespace

Table armFields(ArmParams& a, ArmPhysicsParams& physics) {
  const Check joint = closed(-3.5, 3.5);  // wider than every URDF limit; the arm clamps
  ArmPhysicsParams& p = physics;
  return {
      nameField("arm.strategy", a.strategy, strategyNames()),
      realField("arm.torso_m", a.torso_m, closed(0.0, 0.35)),
      realField("arm.finger_open_m", a.finger_open_m, closed(0.0, 0.045)),
      arrayField("arm.presets.arm_out", a.arm_out, joint),
      arrayField("arm.presets.grab_high", a.grab_high, joint),
      arrayField("arm.presets.grab_low", a.grab_low, joint),
      arrayField("arm.presets.basket", a.basket, joint),
      arrayField("arm.presets.tuck", a.tuck, joint),
      realField("arm.joint_tolerance_rad", a.joint_tolerance_rad, positive()),
      realField("arm.stop_speed_tol_rad_s", a.stop_speed_tol_rad_s, nonNegative()),
      realField("arm.pre_grasp_offset_m", a.pre_grasp_offset_m, closed(0.0, 0.5)),
      intField("arm.approach_steps", a.approach_steps, closed(1, 50)),
      realField("arm.lift_m", a.lift_m, closed(0.0, 0.2)),
      intField("arm.ik_restarts", a.ik_restarts, closed(0, 1000)),
      realField("arm.move_timeout_s", a.move_timeout_s, positive()),
      realField("arm.stop_timeout_s", a.stop_timeout_s, positive()),
      realField("arm.gripper_timeout_s", a.gripper_timeout_s, positive()),
      realField("arm.physics.grasp_tolerance_m", p.grasp_tolerance_m, positive()),
      realField("arm.physics.min_finger_contact_m", p.min_finger_contact_m, positive()),
      realField("arm.physics.board_thickness_m", p.board_thickness_m, positive()),
      realField("arm.physics.accel_time_s", p.accel_time_s, positive()),
      realField("arm.physics.collision_step_rad", p.collision_step_rad, closed(1e-4, 0.5)),
      arrayField("arm.physics.basket_center_m", p.basket_center_m, anyValue()),
      realField("arm.physics.basket_half_size_m", p.basket_half_size_m, positive()),
      realField("arm.physics.basket_bottom_z_m", p.basket_bottom_z_m, anyValue()),
      realField("arm.physics.basket_rim_z_m", p.basket_rim_z_m, anyValue()),
  };
}

}  // namespace ab
