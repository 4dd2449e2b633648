// Plain data the robot's software hands to the simulated robot: actuator commands.
#pragma once

namespace ab {

// Wheel speed set-points for the two drive motors (positive = forward).
struct WheelCommand {
  double left_rad_s = 0.0;
  double right_rad_s = 0.0;
};

}  // namespace ab
