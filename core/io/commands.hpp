// Plain data the robot's software hands to the simulated robot: actuator commands.
#pragma once

#include <optional>

#include "core/io/arm_io.hpp"

namespace ab {

// Wheel speed set-points for the two drive motors (positive = forward).
struct WheelCommand {
  double left_rad_s = 0.0;
  double right_rad_s = 0.0;
};

// Everything the software commands in one control step. An absent arm command leaves the arm's
// last target in force.
struct RobotCommand {
  WheelCommand wheels;
  std::optional<ArmCommand> arm;
};

}  // namespace ab
