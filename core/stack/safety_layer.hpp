// The lidar safety layer between the autonomous mission and the wheels: driving forward towards
// an obstacle the newest sweep shows in the footprint's path, it caps the speed so that the gap
// beyond a margin would take reaction_s to cover; inside the margin it stops, backs off a short
// way and asks the mission to plan again from there. It reads only lidar sweeps and the
// measured wheel speeds.
#pragma once

#include <string>

#include "core/io/commands.hpp"
#include "core/io/readings.hpp"
#include "core/robot/stack_params.hpp"

namespace ab {

// The distance the footprint disc (radius_m, centred on the base origin) can move straight
// ahead before it touches a return of `scan` whose bearing from the base lies within
// ±half_angle_rad; +infinity when none lies in the way.
double frontGap_m(const LidarScan& scan, double radius_m, double half_angle_rad);

class SafetyLayer {
 public:
  SafetyLayer(const SafetyParams& params, double footprint_radius_m, double wheel_radius_m);

  // One control step: the mission's wanted command, the newest sweep (nullptr when none came
  // this step) and the measured wheel speeds in; the command to apply out. Appends an event
  // when it stops the base.
  WheelCommand filter(const WheelCommand& wanted, const LidarScan* scan,
                      const WheelSpeeds& measured, double dt_s, std::string* event);
  // True once per finished back-off: the mission should plan again from where the base is.
  bool takeReplan();
  bool active() const { return phase_ != Phase::Clear; }
  int stops() const { return stops_; }

 private:
  enum class Phase { Clear, Backing, Settling };
  SafetyParams params_;
  double radius_m_;
  double wheel_radius_m_;
  Phase phase_ = Phase::Clear;
  double gap_m_ = 1e300;  // from the newest sweep
  double backed_m_ = 0.0;
  double phase_s_ = 0.0;
  bool replan_ = false;
  int stops_ = 0;
};

}  // namespace ab
