// The reference project's turn-then-drive bearing controller; see bearing_controller.hpp.
#include "core/stack/bearing_controller.hpp"

#include <algorithm>
#include <cmath>

namespace ab {

WheelCommand BearingController::step(const ControlInput& in) {
  const double bearing_rad = std::atan2(in.target.y_m - in.pose.y_m, in.target.x_m - in.pose.x_m);
  // wrapAngle picks the nearer of e and e ± 2π, which is what the reference project's angle_check
  // did.
  const double error_rad = wrapAngle(bearing_rad - in.pose.yaw_rad);
  // Turn until the error is below the tolerance; while driving, keep both wheels equal and turn
  // again only once the error has grown past the re-turn threshold. Between the two the path
  // bends freely with whatever the wheels do, which is how unequal wheel lag took the reference
  // project's robot off its line.
  if (std::abs(error_rad) < params_.bearing_tolerance_rad) driving_ = true;
  if (std::abs(error_rad) > params_.bearing_retry_rad) driving_ = false;
  if (!driving_) {
    const double s = error_rad > 0.0 ? params_.turn_speed_rad_s : -params_.turn_speed_rad_s;
    return {-s, s};
  }
  const WheelCommand equal{params_.drive_speed_rad_s, params_.drive_speed_rad_s};
  return params_.velocity_matching ? matchWheelSpeeds(equal, in.measured, params_) : equal;
}

WheelCommand matchWheelSpeeds(const WheelCommand& cmd, const WheelSpeeds& measured,
                              const ControlParams& control) {
  // The reference project applied this only to straight driving (equal, non-zero commands). Its
  // code tested the same condition twice and so only ever slowed the right wheel; this does what
  // the report describes: the faster wheel waits for the slower one.
  if (cmd.left_rad_s != cmd.right_rad_s || cmd.left_rad_s == 0.0) return cmd;
  // Progress of each wheel in the commanded direction. The reference project compared absolute
  // speeds, which counts a wheel still spinning backwards after a turn as "fast"; a wheel going the
  // wrong way has made no progress, so it is taken as 0.
  const double sign = cmd.left_rad_s > 0.0 ? 1.0 : -1.0;
  const double left = std::max(0.0, sign * measured.left_rad_s);
  const double right = std::max(0.0, sign * measured.right_rad_s);
  if (std::abs(left - right) <= control.matching_tolerance_rad_s) return cmd;
  // Never more than the command itself: the offset lets the faster wheel lead the slower one
  // by a little, not run faster than it was asked to (which would turn the robot for good).
  const double lead = std::min(left, right) + control.matching_offset_rad_s;
  const double matched = sign * std::min(std::abs(cmd.left_rad_s), lead);
  WheelCommand out = cmd;
  if (left > right)
    out.left_rad_s = matched;
  else
    out.right_rad_s = matched;
  return out;
}

}  // namespace ab
