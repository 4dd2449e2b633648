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
  // The reference project's code, as it ran:
  //   if (vL == vR and vL != 0):
  //       if (abs(lin_velL - lin_velR) > TOLERANCE): vR = min(abs(lin_velL), abs(lin_velR)) + 0.1
  //       elif (abs(lin_velR - lin_velL) > TOLERANCE): vL = ...   (the same test: never taken)
  // Only straight driving (equal, non-zero commands) is matched, and only the right wheel is
  // ever commanded: the slower wheel's absolute measured speed plus the offset, whichever
  // wheel is slower. In the store the left wheel is the weak one, so mostly this holds the
  // right wheel back to the left's speed ("sent the faster wheel the true speed of the slower
  // wheel"); right after a turn it also holds the right wheel near whichever of the two is
  // nearer rest, which keeps the turn going a little (a wheel spinning backwards counts by its
  // absolute speed). That overshoot after each turn is part of the fix's behaviour: the path
  // swings to both sides of the line instead of bending to one.
  if (cmd.left_rad_s != cmd.right_rad_s || cmd.left_rad_s == 0.0) return cmd;
  if (std::abs(measured.left_rad_s - measured.right_rad_s) <= control.matching_tolerance_rad_s)
    return cmd;
  WheelCommand out = cmd;
  out.right_rad_s = std::min(std::abs(measured.left_rad_s), std::abs(measured.right_rad_s)) +
                    control.matching_offset_rad_s;
  return out;
}

}  // namespace ab
