// Wheel/floor traction of the differential-drive base: linear creep forces solved implicitly
// (stable for any slip stiffness at the physics step), limited by each wheel's friction circle.
#pragma once

namespace ab {

// Everything in the base's body frame (x forward, y left), origin = wheel-axle centre = the
// body's centre of mass. Wheel contact points are (0, +half_track) left and (0, -half_track) right.
struct TractionInput {
  double vx_m_s = 0.0;  // body velocity at the step start
  double vy_m_s = 0.0;
  double yaw_rate_rad_s = 0.0;
  double wheel_left_m_s = 0.0;  // wheel surface speeds over the step (r * mean omega)
  double wheel_right_m_s = 0.0;
  double ext_fx_n = 0.0;  // other forces on the body during the step (torso sway reaction)
  double ext_fy_n = 0.0;
  double ext_torque_n_m = 0.0;
  double mass_kg = 1.0;
  double yaw_inertia_kg_m2 = 1.0;
  double half_track_m = 0.2;
  double slip_stiffness_n_per_m_s = 1.0;  // C, per wheel, longitudinal and lateral
  double max_force_n = 1.0;               // mu * N per wheel
  double step_s = 0.016;
};

struct TractionForces {
  double left_long_n = 0.0, left_lat_n = 0.0;  // ground force on the base at the left wheel
  double right_long_n = 0.0, right_lat_n = 0.0;
  bool left_sliding = false, right_sliding = false;  // clamped to the friction circle
  // The resulting generalised force on the body (body frame).
  double fx_n = 0.0, fy_n = 0.0, torque_n_m = 0.0;
};

// Solves (I + C h J M^-1 J^T) lambda = -C (J u - w + h J M^-1 F_ext) for the four creep forces
// (backward Euler on the creep: the force that the slip at the step END calls for), then clamps
// each wheel to its friction circle and re-solves the other wheel with the clamped one fixed.
TractionForces solveTraction(const TractionInput& in);

}  // namespace ab
