// The built-in controllers' shared pieces: the Controller interface (core/robot/controller.hpp)
// and the reference project's wheel-speed matching fix, which either controller may apply.
#pragma once

#include "core/robot/controller.hpp"
#include "core/stack/odometry.hpp"

namespace ab {

// Wheel commands that turn the reference project's equal-speed command into matched speeds: while
// the two measured wheel speeds differ by more than the tolerance, the faster wheel is commanded
// the slower one's measured speed plus the offset (the reference project's report, "Autonomous IK
// with Waypoints").
WheelCommand matchWheelSpeeds(const WheelCommand& cmd, const WheelSpeeds& measured,
                              const ControlParams& control);

}  // namespace ab
