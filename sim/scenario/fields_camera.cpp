// The robot.sensors.camera section of the schema (CameraParams): the head camera's intrinsics and noise.
#include "sim/scenario/fields.hpp"

namespace ab {

Table cameraFields(CameraSim& c) {
  constexpr bool D = true;  // drawable
  const Check pos = positive(), nonneg = nonNegative(), any = anyValue();
  return {
      boolField("robot.sensors.camera.enabled", c.enabled),
      intField("robot.sensors.camera.width_px", c.width_px, closed(8, 4096)),
      intField("robot.sensors.camera.height_px", c.height_px, closed(8, 4096)),
      realField("robot.sensors.camera.hfov_rad", c.hfov_rad, {0.0, 3.0, true, false}),
      realField("robot.sensors.camera.rate_hz", c.rate_hz, pos),
      realField("robot.sensors.camera.head_pan_rad", c.head_pan_rad, any, D),
      realField("robot.sensors.camera.head_tilt_rad", c.head_tilt_rad, any, D),
      realField("robot.sensors.camera.torso_lift_m", c.torso_lift_m, closed(0.0, 0.35), D),
      realField("robot.sensors.camera.pixel_noise_std", c.pixel_noise_std, nonneg, D),
      realField("robot.sensors.camera.exposure_gain", c.exposure_gain, pos, D),
  };
}

}  // namespace ab
