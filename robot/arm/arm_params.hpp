// The built-in stack's arm settings (arm.*; part of StackSettings): how it finds grasp
// configurations (the reference project's joint presets or inverse kinematics), its tolerances
// and timeouts. What the simulated world does with the arm (arm.physics.*) is the simulator's:
// sim/scenario/arm_physics_params.hpp.
#pragma once

#include <array>
#include <string>

namespace ab {

// Joint angles for arm_1..arm_7 (rad).
using ArmPreset = std::array<double, 7>;

struct ArmParams {
  // How it grasps: a strategy of the grasp machine's table (armStrategies, robot/arm).
  std::string strategy = "preset";
  double torso_m = 0.35;         // the reference project kept the torso fully lifted
  double finger_open_m = 0.045;  // the reference project's open gripper (per finger)
  // The reference project's presets, from its controller code.
  ArmPreset arm_out{1.3, -0.2, 0.0, -0.2, 0.0, 0.0, 0.0};
  ArmPreset grab_high{2.68, 0.3, -1.0, -0.32, -2.07, 1.2, 2.07};
  ArmPreset grab_low{2.68, -0.4, -1.0, -0.32, -2.07, 1.2, 2.07};
  ArmPreset basket{1.6, 1.02, 0.0, 2.29, -2.07, 1.39, 2.07};
  // The autonomous mission drives with the arm tucked (PAL's TIAGo "home" pose; its wrist stays
  // within the base's footprint, where the basket preset reaches 0.52 m ahead of base_link).
  ArmPreset tuck{0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0};
  double joint_tolerance_rad = 1e-3;   // a move is done when every joint is this close
  double stop_speed_tol_rad_s = 1e-3;  // "both wheel speeds zero", from encoder deltas
  double pre_grasp_offset_m = 0.25;    // ik: pre-grasp point this far back along the approach
  int approach_steps = 5;              // ik: straight-line approach in this many IK waypoints
  double lift_m = 0.03;                // ik: lift after closing, before retreating
  int ik_restarts = 20;                // ik: random restarts after the seeded attempt
  double move_timeout_s = 20.0;        // any arm move
  double stop_timeout_s = 10.0;        // waiting for the wheels to stop
  double gripper_timeout_s = 3.0;      // closing or opening the fingers
};

}  // namespace ab
