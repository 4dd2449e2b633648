// Plain data crossing the robot boundary for the arm: what the arm software commands (joint
// targets, finger target) and what the arm's sensors report back (joint and finger positions).
#pragma once

#include <array>
#include <optional>

namespace ab {

// Joint order everywhere: [0] torso_lift_joint (m), [1..7] arm_1..arm_7 (rad).
inline constexpr int kArmJointCount = 8;
using ArmJointArray = std::array<double, kArmJointCount>;

// A position command: the arm moves to `joints` along a timed profile; each finger moves to
// `finger_m` (0 = closed, 0.045 = open) and stops early when it closes on an object.
struct ArmCommand {
  ArmJointArray joints{};
  double finger_m = 0.0;
  // Webots' motors instead of the timed profile: when given, each joint follows its own target
  // on its own, at most at this speed (rad/s, m/s; within the joint's limit), under Webots'
  // position controller (velocity = 10/s x error, capped at the speed).
  std::optional<ArmJointArray> joint_speed;
  double finger_speed_m_s = 0.0;  // > 0: the fingers' speed (within the model's); 0: the model's
};

// The arm's encoders and the gripper's finger position and effort flag, as a real TIAGo reports.
struct ArmReading {
  double t_s = 0.0;
  ArmJointArray joints{};
  double finger_m = 0.0;         // per-finger opening, 0 .. 0.045 m
  bool moving = false;           // a joint profile is still running
  bool gripper_stalled = false;  // fingers stopped before their target: closed on something
};

}  // namespace ab
