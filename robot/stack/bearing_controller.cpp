// The reference project's turn-then-drive bearing controller; see bearing_controller.hpp.
#include "robot/stack/bearing_controller.hpp"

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
  // The reference project's code as it committed it, for equal non-zero commands:
  //   if lin_velL < lin_velR - TOLERANCE: vR = abs(lin_velL) + 0.1
  //   elif lin_velR < lin_velL - TOLERANCE: vL = abs(lin_velR) + 0.1
  // with lin_vel the encoders' measured speeds: the faster wheel is sent the slower wheel's
  // measured speed plus the offset, until both match within TOLERANCE. In the store the left
  // wheel is the weak one, so mostly this holds the right wheel back to the left's speed ("sent
  // the faster wheel the true speed of the slower wheel").
  if (cmd.left_rad_s != cmd.right_rad_s || cmd.left_rad_s == 0.0) return cmd;
  const double tolerance = control.matching_tolerance_rad_s;
  WheelCommand out = cmd;
  if (measured.left_rad_s < measured.right_rad_s - tolerance)
    out.right_rad_s = std::abs(measured.left_rad_s) + control.matching_offset_rad_s;
  else if (measured.right_rad_s < measured.left_rad_s - tolerance)
    out.left_rad_s = std::abs(measured.right_rad_s) + control.matching_offset_rad_s;
  return out;
}

}  // namespace ab
