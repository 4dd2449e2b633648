// Odometry integration; see odometry.hpp.
#include "robot/stack/odometry.hpp"

#include <cmath>

namespace ab {

void Odometry::reset(const EncoderReading& encoders, const CompassReading& compass) {
  pose_ = {};
  measured_ = {};
  last_encoders_ = encoders;
  compass_at_reset_rad_ = compass.yaw_rad;
}

void Odometry::update(const EncoderReading& encoders, const CompassReading& compass,
                      const WheelCommand& applied) {
  const double dt_s = encoders.t_s - last_encoders_.t_s;
  if (dt_s <= 0.0) return;
  const double dleft_rad = encoders.left_rad - last_encoders_.left_rad;
  const double dright_rad = encoders.right_rad - last_encoders_.right_rad;
  last_encoders_ = encoders;
  measured_ = {dleft_rad / dt_s, dright_rad / dt_s};

  const bool from_commands = params_.source == OdometrySource::Commands;
  const double left_m = params_.left_gain * params_.wheel_radius_m *
                        (from_commands ? applied.left_rad_s * dt_s : dleft_rad);
  const double right_m = params_.right_gain * params_.wheel_radius_m *
                         (from_commands ? applied.right_rad_s * dt_s : dright_rad);
  const double distance_m = 0.5 * (left_m + right_m);
  double dyaw_rad = (right_m - left_m) / params_.track_m;
  if (params_.heading == HeadingSource::Compass)
    dyaw_rad = wrapAngle(compass.yaw_rad - compass_at_reset_rad_ - pose_.yaw_rad);

  // The reference project advanced x, y along the old heading (Euler). Moving along the chord of
  // the arc instead is exact for motion of constant curvature over the interval, so with perfect
  // encoders the only integration error left is the curvature change within one control step.
  const double half_rad = 0.5 * dyaw_rad;
  const double chord_m =
      std::abs(half_rad) < 1e-9 ? distance_m : distance_m * std::sin(half_rad) / half_rad;
  pose_.x_m += chord_m * std::cos(pose_.yaw_rad + half_rad);
  pose_.y_m += chord_m * std::sin(pose_.yaw_rad + half_rad);
  pose_.yaw_rad = wrapAngle(pose_.yaw_rad + dyaw_rad);
}

}  // namespace ab
