// Plain data the robot's software hands to the simulated robot: actuator commands.
#pragma once

#include <optional>

#include "robot/api/arm_io.hpp"

namespace ab {

// Wheel speed set-points for the two drive motors (positive = forward).
struct WheelCommand {
  double left_rad_s = 0.0;
  double right_rad_s = 0.0;
};

// Head set-points: head_1_joint (pan, positive turns left) and head_2_joint (tilt, negative looks
// down). The head moves fast next to the camera's frame interval, so a command holds from the
// next frame on.
struct HeadCommand {
  double pan_rad = 0.0;
  double tilt_rad = 0.0;
};

// Everything the software commands in one control step. An absent arm or head command leaves
// the last target in force.
struct RobotCommand {
  WheelCommand wheels;
  std::optional<ArmCommand> arm;
  std::optional<HeadCommand> head;
};

}  // namespace ab
