// Normal load on the two drive wheels, moved between them by the roll moment of the base and of
// the swaying torso, and the effective rolling radius each wheel's load gives it. A loaded wheel
// rolls a little less far per radian than an unloaded one while its encoder counts the same
// radians: how the tall torso's sway changes the base's path "without impacting the wheel speed".
#pragma once

#include "sim/scenario/robot_params.hpp"

namespace ab {

inline constexpr double kGravity_m_s2 = 9.81;

// Body frame (x forward, y left); heights above the floor.
struct LoadTransferInput {
  double track_m = 0.4;          // true distance between the wheel contacts
  double static_load_n = 100.0;  // each drive wheel's load at rest
  double base_mass_kg = 0.0;
  double base_com_height_m = 0.0;
  double base_accel_y_m_s2 = 0.0;  // the base's lateral acceleration
  double torso_mass_kg = 0.0;
  double torso_com_height_m = 0.0;
  double torso_offset_y_m = 0.0;  // the torso's lateral displacement from rest (its sway)
  // The torso's lateral force on the base, -m a_torso: the force the base must give it.
  double torso_force_on_base_y_n = 0.0;
};

struct WheelLoads {
  double left_n = 0.0;
  double right_n = 0.0;
};

// The robot's masses and centre-of-mass heights, with the torso lift at `torso_lift_m`; the
// motion (accelerations, the torso's offset and force) is left at rest.
LoadTransferInput loadTransferInput(const RobotParams& robot, double track_m,
                                    double static_load_n, double torso_lift_m);

// The ground's normal forces: the casters lie on the centre line, so the drive wheels carry the
// whole roll moment, m g y - m a_y h summed over base and torso. A wheel's load never drops
// below 0 (it would lift off; the other one then carries both shares).
WheelLoads wheelLoads(const LoadTransferInput& in);

// `free_radius_m` at the static load, shrinking by (load - static) / stiffness; a stiffness of 0
// is a rigid wheel.
double rollingRadius_m(double free_radius_m, double load_n, double static_load_n,
                       double stiffness_n_per_m);

}  // namespace ab
