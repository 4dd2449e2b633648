// The built-in controllers' shared pieces: the Controller interface (robot/api/controller.hpp)
// and the reference project's wheel-speed matching fix, which either controller may apply.
#pragma once

#include "robot/api/controller.hpp"
#include "robot/stack/control_params.hpp"
#include "robot/stack/odometry.hpp"

namespace ab {

// The reference project's wheel-speed matching fix, as its report codes it ("Autonomous IK with
// Waypoints"): for an equal, non-zero command, while the two measured wheel speeds differ by
// more than the tolerance, the right wheel is commanded the smaller absolute measured speed plus
// the offset (its second branch, for the left wheel, repeats the first one's test and never
// runs). Any other command is returned unchanged.
WheelCommand matchWheelSpeeds(const WheelCommand& cmd, const WheelSpeeds& measured,
                              const ControlParams& control);

}  // namespace ab
