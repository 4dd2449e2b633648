// Pure pursuit with per-wheel PI speed loops; see pursuit_controller.hpp.
#include "robot/stack/pursuit_controller.hpp"

#include <algorithm>
#include <cmath>

#include "robot/stack/wheel_sync.hpp"

namespace ab {
namespace {

// The point `lookahead_m` ahead of the projection of `p` on segment a→b, clamped to b.
Point2 lookaheadPoint(const Point2& a, const Point2& b, const Pose2& p, double lookahead_m) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double len2 = dx * dx + dy * dy;
  if (len2 < 1e-12) return b;
  const double len = std::sqrt(len2);
  const double along = ((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len;
  const double s = std::clamp(along + lookahead_m, 0.0, len);
  return {a.x_m + dx * s / len, a.y_m + dy * s / len};
}

constexpr double kSpinEnterRad = 0.8;  // turn on the spot above this heading error ...
constexpr double kSpinExitRad = 0.05;  // ... until it is below this one
// Approaching a stop the speed ramp plans with this share of max_accel_m_s2: the set-point can
// follow the full rate, but a wheel with a 0.6 s lag cannot (its PI loop saturates), and
// planned with the full rate the base reaches the point at 0.33 m/s instead of 0.1 m/s. The
// final gain (1/s) leaves 0.1 m/s within the 0.05 m goal tolerance.
constexpr double kStopDecelShare = 0.5;
constexpr double kFinalGain = 2.0;

// The lead the faster wheel may keep over the slower one's progress (wheel_sync.hpp).
constexpr double kSyncLeadRadS = 0.3;

}  // namespace

WheelCommand PursuitController::step(const ControlInput& in) {
  const Point2 goal = lookaheadPoint(in.segment_start, in.target, in.pose, params_.lookahead_m);
  const double dx = goal.x_m - in.pose.x_m, dy = goal.y_m - in.pose.y_m;
  const double alpha_rad = wrapAngle(std::atan2(dy, dx) - in.pose.yaw_rad);
  const double to_target_m = std::hypot(in.target.x_m - in.pose.x_m, in.target.y_m - in.pose.y_m);

  // From rest (a leg's start, after a stop) an arc towards a look-ahead point well off the
  // heading swings the base sideways before it straightens out, and with unequal wheel lag the
  // faster wheel first turns it the wrong way: near a shelf that is a collision. So from rest
  // the base turns on the spot first above the smaller align_first_rad.
  const bool at_rest = speed_m_s_ <= params_.max_accel_m_s2 * in.dt_s;
  if (std::abs(alpha_rad) > kSpinEnterRad ||
      (at_rest && std::abs(alpha_rad) > params_.align_first_rad))
    spinning_ = true;
  if (std::abs(alpha_rad) < kSpinExitRad) spinning_ = false;

  const double max_speed_m_s = params_.drive_speed_rad_s * wheel_radius_m_;
  double v_target = spinning_ ? 0.0 : max_speed_m_s * std::cos(alpha_rad);
  // The speed from which the ramp can still stop at the target, and over the last stretch at
  // most kFinalGain × the distance left: once the target is reached the command drops to zero
  // and the lagging wheel coasts on for about its time constant, arcing the base past the point.
  if (in.stop_at_target) {
    const double decel_m_s2 = kStopDecelShare * params_.max_accel_m_s2;
    v_target =
        std::min({v_target, std::sqrt(2.0 * decel_m_s2 * to_target_m), kFinalGain * to_target_m});
  }
  const double dv = params_.max_accel_m_s2 * in.dt_s;
  speed_m_s_ = std::clamp(v_target, speed_m_s_ - dv, speed_m_s_ + dv);

  double yaw_rate_rad_s;
  if (spinning_) {
    const double max_rate = 2.0 * params_.turn_speed_rad_s * wheel_radius_m_ / track_m_;
    yaw_rate_rad_s = std::clamp(params_.heading_kp * alpha_rad, -max_rate, max_rate);
  } else {
    // Pure pursuit: the arc through the look-ahead point has curvature 2 sin α / d.
    const double d = std::max(std::hypot(dx, dy), 1e-3);
    yaw_rate_rad_s = speed_m_s_ * 2.0 * std::sin(alpha_rad) / d;
  }

  WheelSpeeds desired{(speed_m_s_ - 0.5 * track_m_ * yaw_rate_rad_s) / wheel_radius_m_,
                      (speed_m_s_ + 0.5 * track_m_ * yaw_rate_rad_s) / wheel_radius_m_};
  // The faster wheel waits for the slower one: a motor that cannot spin up as fast as the other
  // (its PI loop saturated) would otherwise bend an arc, or a turn on the spot, into a swing
  // about the slow wheel. Both set-points are scaled by the share the slower wheel has reached,
  // plus a lead, and the ramp restarts from the scaled speed so that it cannot run ahead (it
  // would then plan its stops from a speed the base does not have).
  const double share = wheelSyncShare(desired, in.measured, kSyncLeadRadS);
  desired.left_rad_s *= share;
  desired.right_rad_s *= share;
  speed_m_s_ *= share;
  // PI on each wheel's measured speed: a wheel that lags gets a larger command until it has
  // caught up, so both follow the desired speeds at the same pace whatever their time constants.
  // The integrators are clamped so the loop cannot wind up while a wheel is at its limits.
  const double err_left = desired.left_rad_s - in.measured.left_rad_s;
  const double err_right = desired.right_rad_s - in.measured.right_rad_s;
  const double limit_rad = 0.5;
  integral_left_rad_ = std::clamp(integral_left_rad_ + err_left * in.dt_s, -limit_rad, limit_rad);
  integral_right_rad_ =
      std::clamp(integral_right_rad_ + err_right * in.dt_s, -limit_rad, limit_rad);
  constexpr double kp = 0.8, ki = 4.0;
  return {desired.left_rad_s + kp * err_left + ki * integral_left_rad_,
          desired.right_rad_s + kp * err_right + ki * integral_right_rad_};
}

}  // namespace ab
