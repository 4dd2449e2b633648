// The robot: section of the schema (RobotParams). Every numeric key here may be given as
// {uniform: [lo, hi]} for per-episode draws; the checks say which values make physical sense.
#include <numbers>

#include "sim/scenario/fields.hpp"

namespace ab {

Table robotFields(RobotParams& r) {
  constexpr bool D = true;  // drawable
  const Check pos = positive(), nonneg = nonNegative(), any = anyValue();
  const Check share{0.0, 1.0, true, false};  // (0, 1]: some weight must rest on the wheels
  const Check fov{0.0, 2.0 * std::numbers::pi, true, false};
  BaseParams& b = r.base;
  WheelLagParams& w = r.wheels;
  SwayParams& s = r.sway;
  EncoderParams& e = r.encoders;
  LidarParams& l = r.lidar;
  Table t = {
      realField("robot.start.x_m", r.start.x_m, any, D),
      realField("robot.start.y_m", r.start.y_m, any, D),
      realField("robot.start.yaw_rad", r.start.yaw_rad, any, D),
      boolField("robot.noise.enabled", r.noise_enabled),

      realField("robot.base.wheel_radius_m", b.wheel_radius_m, pos, D),
      realField("robot.base.track_m", b.track_m, pos, D),
      realField("robot.base.wheel_diameter_ratio", b.wheel_diameter_ratio, pos, D),
      realField("robot.base.track_scale", b.track_scale, pos, D),
      realField("robot.base.footprint_radius_m", b.footprint_radius_m, pos, D),
      realField("robot.base.mass_kg", b.mass_kg, pos, D),
      realField("robot.base.yaw_inertia_kg_m2", b.yaw_inertia_kg_m2, pos, D),
      realField("robot.base.max_wheel_speed_rad_s", b.max_wheel_speed_rad_s, pos, D),
      realField("robot.base.max_wheel_accel_rad_s2", b.max_wheel_accel_rad_s2, pos, D),
      realField("robot.base.friction_mu", b.friction_mu, nonneg, D),
      realField("robot.base.slip_stiffness_n_per_m_s", b.slip_stiffness_n_per_m_s, pos, D),
      realField("robot.base.normal_force_share", b.normal_force_share, share, D),
      realField("robot.base.com_height_m", b.com_height_m, nonneg, D),
      realField("robot.base.rolling_radius_stiffness_n_per_m", b.rolling_radius_stiffness_n_per_m,
                nonneg, D),

      realField("robot.wheels.tau_left_s", w.tau_left_s, pos, D),
      realField("robot.wheels.tau_right_s", w.tau_right_s, pos, D),
      realField("robot.wheels.accel_share_left", w.accel_share_left, share, D),
      realField("robot.wheels.accel_share_right", w.accel_share_right, share, D),

      boolField("robot.sway.enabled", s.enabled),
      realField("robot.sway.mass_kg", s.mass_kg, pos, D),
      realField("robot.sway.offset_x_m", s.offset_x_m, any, D),
      realField("robot.sway.com_height_m", s.com_height_m, nonneg, D),
      realField("robot.sway.frequency_hz", s.frequency_hz, pos, D),
      realField("robot.sway.damping_ratio", s.damping_ratio, nonneg, D),
      realField("robot.sway.forcing_std_n", s.forcing_std_n, nonneg, D),
      realField("robot.sway.forcing_interval_s", s.forcing_interval_s, pos, D),

      intField("robot.sensors.encoders.ticks_per_rev", e.ticks_per_rev, atLeast(1), D),
      realField("robot.sensors.encoders.noise_std_rad", e.noise_std_rad, nonneg, D),
      realField("robot.sensors.compass.noise_std_rad", r.compass.noise_std_rad, nonneg, D),

      boolField("robot.sensors.lidar.enabled", l.enabled),
      intField("robot.sensors.lidar.rays", l.rays, closed(1, 100000), D),
      realField("robot.sensors.lidar.fov_rad", l.fov_rad, fov, D),
      realField("robot.sensors.lidar.range_min_m", l.range_min_m, nonneg, D),
      realField("robot.sensors.lidar.range_max_m", l.range_max_m, pos, D),
      realField("robot.sensors.lidar.rate_hz", l.rate_hz, pos, D),
      realField("robot.sensors.lidar.noise_std_m", l.noise_std_m, nonneg, D),
      realField("robot.sensors.lidar.mount_x_m", l.mount_x_m, any, D),
      realField("robot.sensors.lidar.mount_y_m", l.mount_y_m, any, D),
      boolField("robot.sensors.lidar.body_mask", l.body_mask),
      intField("robot.sensors.lidar.mask_first", l.mask_first, nonneg, D),
      intField("robot.sensors.lidar.mask_last", l.mask_last, nonneg, D),
  };
  for (Field& f : cameraFields(r.camera)) t.push_back(std::move(f));
  return t;
}

}  // namespace ab
