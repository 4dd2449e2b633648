// A better controller than the reference project's: pure pursuit along the route segment with a
// speed ramp, turning on the spot only for large heading errors, and a PI loop per wheel on the
// measured wheel speed that compensates unequal wheel lag instead of waiting for the slow wheel.
#pragma once

#include "robot/stack/controller.hpp"

namespace ab {

class PursuitController final : public Controller {
 public:
  PursuitController(const ControlParams& control, const OdometryParams& odometry)
      : params_(control), wheel_radius_m_(odometry.wheel_radius_m), track_m_(odometry.track_m) {}
  WheelCommand step(const ControlInput& in) override;
  void beginSegment() override { spinning_ = false; }

 private:
  ControlParams params_;
  double wheel_radius_m_;
  double track_m_;
  double speed_m_s_ = 0.0;  // the ramped forward speed set-point
  bool spinning_ = false;
  double integral_left_rad_ = 0.0;  // PI wheel loops: ∫(desired − measured) dt
  double integral_right_rad_ = 0.0;
};

}  // namespace ab
