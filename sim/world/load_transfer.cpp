// Roll-moment load transfer between the drive wheels and load-dependent rolling radii; see
// load_transfer.hpp.
#include "sim/world/load_transfer.hpp"

#include <algorithm>

namespace ab {

LoadTransferInput loadTransferInput(const RobotParams& robot, double track_m,
                                    double static_load_n, double torso_lift_m) {
  LoadTransferInput in;
  in.track_m = track_m;
  in.static_load_n = static_load_n;
  in.base_mass_kg = robot.base.mass_kg;
  in.base_com_height_m = robot.base.com_height_m;
  in.torso_mass_kg = robot.sway.mass_kg;
  in.torso_com_height_m = robot.sway.com_height_m + torso_lift_m;
  return in;
}

WheelLoads wheelLoads(const LoadTransferInput& in) {
  // Moment about the line through both contacts that the left wheel's extra load must balance:
  // the torso's weight stands off the centre line by its sway, and every body accelerating
  // sideways loads the wheel on the far side of its acceleration through its height.
  const double moment_n_m = in.torso_mass_kg * kGravity_m_s2 * in.torso_offset_y_m +
                            in.torso_force_on_base_y_n * in.torso_com_height_m -
                            in.base_mass_kg * in.base_accel_y_m_s2 * in.base_com_height_m;
  const double shift_n =
      std::clamp(moment_n_m / in.track_m, -in.static_load_n, in.static_load_n);
  return {in.static_load_n + shift_n, in.static_load_n - shift_n};
}

double rollingRadius_m(double free_radius_m, double load_n, double static_load_n,
                       double stiffness_n_per_m) {
  if (!(stiffness_n_per_m > 0.0)) return free_radius_m;
  return free_radius_m - (load_n - static_load_n) / stiffness_n_per_m;
}

}  // namespace ab
