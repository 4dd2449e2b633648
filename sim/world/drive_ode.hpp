// The robot's continuous internal dynamics as one ODE system integrated by SUNDIALS (ARKODE or
// CVODE): both wheel motors (lag, and acceleration limits speeding up and braking) with their
// angles, and the torso sway oscillator.
#pragma once

#include <array>
#include <memory>

#include "sim/scenario/robot_params.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// Inputs held constant over one physics step.
struct DriveInputs {
  double cmd_left_rad_s = 0.0;  // already clamped to the maximum wheel speed
  double cmd_right_rad_s = 0.0;
  double base_accel_x_m_s2 = 0.0;  // body-frame acceleration of the torso attachment point
  double base_accel_y_m_s2 = 0.0;
  double force_x_n = 0.0;  // random forcing between base and torso (body frame)
  double force_y_n = 0.0;
};

// CVODE statistics summed over all restarts, for the benchmark and the accuracy test.
struct DriveOdeStats {
  long steps = 0;              // accepted internal steps
  long rhs_evals = 0;          // right-hand-side calls, cvHin's included
  long error_test_fails = 0;   // rejected step attempts
  long nonlin_iters = 0;       // fixed-point iterations (CVODE; 0 for the explicit ERK)
  long nonlin_conv_fails = 0;  // fixed-point failures (the step is retried smaller)
  long reinits = 0;
};

// Integrator settings; the defaults are what the simulator uses: ARKODE's ERKStep, a one-step
// method to which a restart costs no order ramp (drive_ode.cpp has the measurements). The
// tolerances keep either integrator within the same documented error bounds.
struct DriveOdeSettings {
  DriveIntegrator integrator = DriveIntegrator::ArkodeErk3;
  double rel_tol = 1e-6;
  double abs_tol_speed_rad_s = 1e-5;
  double abs_tol_angle_rad = 1e-6;
  double abs_tol_sway_m = 1e-6;
  double abs_tol_sway_rate_m_s = 1e-5;
  bool restart_on_jumps = true;  // CVodeReInit where an input jumps
  double init_step_s = 0.0;      // first internal step after a restart; 0 = CVODE's estimate
  // Internal steps allowed per physics step; ~4 are typical, so reaching it means the system
  // became stiff or ill-posed (e.g. an absurdly small wheel lag) and advance() throws.
  long max_steps = 20000;
};

// The settings for `integrator`: CVODE's Adams method meets the bounds at rel_tol 1e-5.
DriveOdeSettings driveOdeSettings(DriveIntegrator integrator);

class DriveOde {
 public:
  explicit DriveOde(const RobotParams& robot, const DriveOdeSettings& settings = {});
  ~DriveOde();
  DriveOde(const DriveOde&) = delete;
  DriveOde& operator=(const DriveOde&) = delete;

  // New inputs for the coming step. `jump` = they changed discontinuously (a new command, a new
  // forcing draw): the integrator restarts there instead of stepping its history across a kink.
  void setInputs(const DriveInputs& inputs, bool jump);
  // Integrates from the current time to exactly t_end_s (a stop time: never past it). A solver
  // failure throws std::runtime_error("CVODE: CVode failed with CV_... (flag): message"); the
  // episode turns it into a status=error row.
  void advance(double t_end_s);
  // Wheels stopped and torso at rest at time t_s; wheel angles are kept.
  void stopAt(double t_s);

  double wheelSpeed(int wheel) const { return y_[kOmegaL + wheel]; }
  // Cumulative wheel angle: the restart offset plus the integrated part.
  double wheelAngle(int wheel) const { return angle_offset_[wheel] + y_[kThetaL + wheel]; }
  double swayX() const { return y_[kDx]; }
  double swayY() const { return y_[kDy]; }
  double swayVx() const { return y_[kDvx]; }
  double swayVy() const { return y_[kDvy]; }
  // Sway stiffness and damping (k, c), for the reaction force on the base.
  double swayStiffness() const { return k_; }
  double swayDamping() const { return c_; }
  DriveOdeStats stats() const;
  // The right-hand side f(y) for the held inputs (CVODE calls it through a C callback).
  void derivatives(const double* y, double* ydot) const;

  // Indices into the state vector.
  static constexpr int kOmegaL = 0, kOmegaR = 1, kThetaL = 2, kThetaR = 3, kDx = 4, kDy = 5,
                       kDvx = 6, kDvy = 7, kSize = 8;

 private:
  void restart();
  // Throws std::runtime_error naming `what`, the flag and CVODE's message if flag < 0.
  void cvCheck(int flag, const char* what) const;

  struct Cvode;  // SUNDIALS handles (CVODE's or ARKODE ERKStep's)
  std::unique_ptr<Cvode> cv_;
  DriveInputs in_;
  std::array<double, kSize> y_{};
  std::array<double, 2> angle_offset_{};
  double t_s_ = 0.0;
  bool need_restart_ = false;
  bool restart_on_jumps_ = true;
  bool erk_ = false;  // ARKODE ERKStep instead of CVODE
  // Parameters.
  double tau_s_[2] = {0.05, 0.05};
  double max_speed_rad_s_ = 0.0;
  double max_accel_rad_s2_[2] = {0.0, 0.0};  // per wheel, speeding up
  double max_brake_rad_s2_ = 0.0;            // both wheels, slowing down
  bool sway_ = false;
  double mass_kg_ = 1.0, k_ = 0.0, c_ = 0.0;
  long reinits_ = 0;
  DriveOdeStats before_;  // the counters up to the last ReInit, which restarts CVODE's own
};

}  // namespace ab
