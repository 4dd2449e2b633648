// SUNDIALS integration (ARKODE ERKStep or CVODE) of the wheel motors and torso sway; see
// drive_ode.hpp.
#include "sim/world/drive_ode.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace ab {

// Integrator choice. CVODE's Adams method is described first, then ARKODE's ERKStep, the default.
// The system is small (8 states) and not stiff: the fastest modes are the
// wheel lags (1/tau ~ 20 1/s for tau = 50 ms) and the sway (~9 rad/s), against a 16 ms step, so
// h*lambda < 1. Adams-Moulton with fixed-point iteration needs no Jacobian and no linear solve,
// which makes each internal step a handful of vector operations. The inputs are piecewise
// constant (command, forcing, base acceleration); CVODE restarts (CVodeReInit) only where they
// jump (a new command or forcing draw, a teleport), and every step ends exactly on the physics
// step through CVodeSetStopTime, so the integrator never looks past an input change. The base
// acceleration changes a little every step as the motion evolves; that is left to the error
// control rather than restarting every step, which would double the cost.
// Tolerances (DriveOdeSettings defaults): relative 1e-5; 1e-5 rad/s on the wheel speeds, 1e-6 rad
// on the angles, 1e-6 m on the sway. Measured against a 1e-11 reference on a hard input sequence
// (commands changing every control step, forcing every 0.1 s): errors stay below 6e-4 rad/s,
// 2e-4 rad of wheel angle (20 um of travel) and 0.2 mm of sway over its 10 s, at ~4 internal
// steps per physics step. The angle error accumulates: over the recorded inputs of a whole
// autonomous episode (1233 s) it reaches 1.4e-3 rad, still under one encoder tick (2 pi / 4096
// = 1.5e-3 rad). 1e-6 costs ~1.7x as much for accuracy nothing downstream can see (the body
// moves by the integrated wheel angles themselves, so encoders and motion stay consistent).
// Restarting at jumps matters: stepping the Adams history across a kink instead is both
// slower (error-test failures) and 10-100x less accurate in the wheel angles.
// Where the time goes (the recorded inputs of an autonomous episode, 77k physics steps of which
// 47% restart; DriveOdeStats): 3.7 internal steps per physics step on average, ~6 in a step
// that restarts and ~1.9 in one that does not, 1.4 fixed-point iterations per internal step,
// 0.13 error-test failures per physics step. A restart costs CVODE's order ramp: it starts at
// order 1 with cvHin's ~1e-8 s (the folded angles restart at 0 against a 1e-6 rad tolerance
// while turning at ~5 rad/s), grows that by up to 1e4, then by up to 10 per step while the
// order rises, and the sway then bounds the step at ~9 ms. Measured not to help (instructions
// per physics step within a few %, mixed signs between the episode and the hard sequence, or
// the error bounds above exceeded): a given first step instead of cvHin (the last step size,
// or 5e-9 .. 1e-4 s), max order 2..5, Anderson acceleration, 1..4 fixed-point iterations, a
// looser nonlinear convergence coefficient, other step-growth limits, fused vector kernels, and
// no stop time (3% cheaper, 3x the sway error). The cost per internal step is CVODE's own
// vector operations on 8 values; the RHS is ~3% of it.
// ARKODE's ERKStep (DriveIntegrator::ArkodeErk3, Bogacki-Shampine 3(2)) avoids the order ramp:
// a reset keeps nothing but the state and the next step is as long as the error allows. With
// rel_tol 1e-6 (at 1e-5 the wheel angles miss their bound on the hard sequence: 3.0e-4 rad) it
// stays within the bounds above (2.2e-5 rad/s, 1.0e-4 rad, 0.03 mm) and costs 1.0 us per
// physics step against CVODE's 4.0 us on BM_DriveOdeStep's episode-like inputs (one core):
// 1.0 internal step and 3.6 RHS calls per physics step. Orders 2, 4 and 5 measured slower.
// It is the simulator's default (sim.drive_integrator: arkode_erk3). On scenarios/autonomous.yaml's
// 50 seeds (the weak left motor, pure pursuit's wheel synchronisation and the safety layer on) it
// takes 13.5 % less CPU time for the whole run than CVODE (71.4 against 82.5 s), and `compare`
// finds no change in blocks (7.72 against 7.74), collisions (0 both), map accuracy or drift.
// (Before the wheel synchronisation and the safety layer, two of those episodes collided under
// ERKStep where CVODE's did not, a cause never found; with both in place neither collides.)
namespace {
// The integrated wheel angles are folded into an offset at each restart and whenever they
// exceed this, so the relative tolerance never loosens with the distance driven.
constexpr double kMaxIntegratedAngle_rad = 64.0;

// The speed band about rest over which a wheel's acceleration limit goes from braking's to
// speeding up's (see derivatives()).
constexpr double kLimitBlendRadS = 0.3;

// A non-finite derivative (a NaN command, a diverging state) is reported as a recoverable
// right-hand-side failure: CVODE retries with a smaller step and, if that cannot help, returns
// CV_FIRST_RHSFUNC_ERR or CV_REPTD_RHSFUNC_ERR, which advance() turns into an exception instead
// of NaNs flowing into the physics.
int cvRhs(sunrealtype, N_Vector y, N_Vector ydot, void* user) {
  static_cast<const DriveOde*>(user)->derivatives(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  const double* d = N_VGetArrayPointer(ydot);
  return std::all_of(d, d + DriveOde::kSize, [](double v) { return std::isfinite(v); }) ? 0 : 1;
}

// CVODE reports the details of an error (the time, the step size) through its error handler;
// the last message is kept for the exception rather than printed to stderr.
void cvErrHandler(int error_code, const char*, const char*, char* msg, void* data) {
  if (error_code < 0) *static_cast<std::string*>(data) = msg;
}

}  // namespace

struct DriveOde::Cvode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  SUNNonlinearSolver nls = nullptr;
  void* mem = nullptr;  // CVODE's, or ERKStep's when the integrator is ArkodeErk3
  bool erk = false;
  std::string last_error;  // the solver's last error message (cvErrHandler)
  ~Cvode() {
    if (mem != nullptr) {
      if (erk)
        ERKStepFree(&mem);
      else
        CVodeFree(&mem);
    }
    if (nls != nullptr) SUNNonlinSolFree(nls);
    if (abstol != nullptr) N_VDestroy(abstol);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }
};

DriveOdeSettings driveOdeSettings(DriveIntegrator integrator) {
  DriveOdeSettings s;
  s.integrator = integrator;
  if (integrator == DriveIntegrator::CvodeAdams) s.rel_tol = 1e-5;
  return s;
}

DriveOde::DriveOde(const RobotParams& robot, const DriveOdeSettings& settings)
    : restart_on_jumps_(settings.restart_on_jumps),
      erk_(settings.integrator == DriveIntegrator::ArkodeErk3) {
  tau_s_[0] = robot.wheels.tau_left_s;
  tau_s_[1] = robot.wheels.tau_right_s;
  if (!(tau_s_[0] > 0.0) || !(tau_s_[1] > 0.0))
    throw std::invalid_argument("wheel tau must be > 0");
  max_speed_rad_s_ = robot.base.max_wheel_speed_rad_s;
  max_accel_rad_s2_[0] = robot.base.max_wheel_accel_rad_s2 * robot.wheels.accel_share_left;
  max_accel_rad_s2_[1] = robot.base.max_wheel_accel_rad_s2 * robot.wheels.accel_share_right;
  max_brake_rad_s2_ = robot.base.max_wheel_accel_rad_s2;
  sway_ = robot.swayActive();
  mass_kg_ = robot.sway.mass_kg;
  const double wn = 2.0 * std::numbers::pi * robot.sway.frequency_hz;
  k_ = mass_kg_ * wn * wn;
  c_ = 2.0 * robot.sway.damping_ratio * std::sqrt(k_ * mass_kg_);
  if (sway_ && !(mass_kg_ > 0.0)) throw std::invalid_argument("sway mass must be > 0");

  cv_ = std::make_unique<Cvode>();
  {
    if (SUNContext_Create(nullptr, &cv_->ctx) != 0)
      throw std::runtime_error("CVODE: SUNContext_Create failed");
    cv_->y = N_VNew_Serial(kSize, cv_->ctx);
    cv_->abstol = N_VNew_Serial(kSize, cv_->ctx);
    if (cv_->y == nullptr || cv_->abstol == nullptr)
      throw std::runtime_error("CVODE: N_VNew_Serial failed");
    N_VConst(0.0, cv_->y);
    double* tol = N_VGetArrayPointer(cv_->abstol);
    tol[kOmegaL] = tol[kOmegaR] = settings.abs_tol_speed_rad_s;
    tol[kThetaL] = tol[kThetaR] = settings.abs_tol_angle_rad;
    tol[kDx] = tol[kDy] = settings.abs_tol_sway_m;
    tol[kDvx] = tol[kDvy] = settings.abs_tol_sway_rate_m_s;
    if (erk_) {
      // One-step: no nonlinear solver, and a reset (at a jump) keeps nothing but the state.
      cv_->erk = true;
      cv_->mem = ERKStepCreate(cvRhs, 0.0, cv_->y, cv_->ctx);
      if (cv_->mem == nullptr) throw std::runtime_error("ARKODE: ERKStepCreate failed");
      cvCheck(ERKStepSetErrHandlerFn(cv_->mem, cvErrHandler, &cv_->last_error),
              "ERKStepSetErrHandlerFn");
      cvCheck(ERKStepSetUserData(cv_->mem, this), "ERKStepSetUserData");
      cvCheck(ERKStepSVtolerances(cv_->mem, settings.rel_tol, cv_->abstol), "ERKStepSVtolerances");
      cvCheck(ERKStepSetOrder(cv_->mem, 3), "ERKStepSetOrder");
      cvCheck(ERKStepSetMaxNumSteps(cv_->mem, settings.max_steps), "ERKStepSetMaxNumSteps");
      if (settings.init_step_s > 0.0)
        cvCheck(ERKStepSetInitStep(cv_->mem, settings.init_step_s), "ERKStepSetInitStep");
      return;
    }
    cv_->mem = CVodeCreate(CV_ADAMS, cv_->ctx);
    if (cv_->mem == nullptr) throw std::runtime_error("CVODE: CVodeCreate failed");
    cvCheck(CVodeSetErrHandlerFn(cv_->mem, cvErrHandler, &cv_->last_error), "CVodeSetErrHandlerFn");
    cvCheck(CVodeInit(cv_->mem, cvRhs, 0.0, cv_->y), "CVodeInit");
    cvCheck(CVodeSetUserData(cv_->mem, this), "CVodeSetUserData");
    cvCheck(CVodeSVtolerances(cv_->mem, settings.rel_tol, cv_->abstol), "CVodeSVtolerances");
    cv_->nls = SUNNonlinSol_FixedPoint(cv_->y, 0, cv_->ctx);
    if (cv_->nls == nullptr) throw std::runtime_error("CVODE: SUNNonlinSol_FixedPoint failed");
    cvCheck(CVodeSetNonlinearSolver(cv_->mem, cv_->nls), "CVodeSetNonlinearSolver");
    cvCheck(CVodeSetMaxNumSteps(cv_->mem, settings.max_steps), "CVodeSetMaxNumSteps");
    if (settings.init_step_s > 0.0)
      cvCheck(CVodeSetInitStep(cv_->mem, settings.init_step_s), "CVodeSetInitStep");
  }
}

DriveOde::~DriveOde() = default;

void DriveOde::cvCheck(int flag, const char* what) const {
  if (flag >= 0) return;
  char* name = erk_ ? ERKStepGetReturnFlagName(flag)
                    : CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS 6
  std::string text = std::string(erk_ ? "ARKODE: " : "CVODE: ") + what + " failed with " + name +
                     " (" + std::to_string(flag) + ")";
  std::free(name);
  const std::string detail = std::exchange(cv_->last_error, {});
  if (!detail.empty()) text += ": " + detail;
  throw std::runtime_error(text);
}

void DriveOde::derivatives(const double* y, double* ydot) const {
  for (int w = 0; w < 2; ++w) {
    const double cmd = std::clamp(w == 0 ? in_.cmd_left_rad_s : in_.cmd_right_rad_s,
                                  -max_speed_rad_s_, max_speed_rad_s_);
    const double accel = (cmd - y[kOmegaL + w]) / tau_s_[w];
    // The wheel's speed along the acceleration: >= 0 speeding up (or from rest), < 0 braking.
    // The limit goes over from braking's to speeding up's within kLimitBlendRadS of rest, as a
    // regularised friction does: a step between them at zero speed would stall CVODE's
    // fixed-point iteration every time a wheel reverses.
    const double along = accel >= 0.0 ? y[kOmegaL + w] : -y[kOmegaL + w];
    const double braking = std::clamp(-along / kLimitBlendRadS, 0.0, 1.0);
    const double limit =
        max_accel_rad_s2_[w] + braking * (max_brake_rad_s2_ - max_accel_rad_s2_[w]);
    ydot[kOmegaL + w] = std::clamp(accel, -limit, limit);
    ydot[kThetaL + w] = y[kOmegaL + w];
  }
  if (sway_) {
    // m (d'' + a_base) = -k d - c d' + F_r, in the base frame.
    ydot[kDx] = y[kDvx];
    ydot[kDy] = y[kDvy];
    ydot[kDvx] = (-k_ * y[kDx] - c_ * y[kDvx] + in_.force_x_n) / mass_kg_ - in_.base_accel_x_m_s2;
    ydot[kDvy] = (-k_ * y[kDy] - c_ * y[kDvy] + in_.force_y_n) / mass_kg_ - in_.base_accel_y_m_s2;
  } else {
    ydot[kDx] = ydot[kDy] = ydot[kDvx] = ydot[kDvy] = 0.0;
  }
}

void DriveOde::setInputs(const DriveInputs& inputs, bool jump) {
  in_ = inputs;
  need_restart_ = need_restart_ || (jump && restart_on_jumps_);
}

void DriveOde::restart() {
  for (int w = 0; w < 2; ++w) {
    angle_offset_[w] += y_[kThetaL + w];
    y_[kThetaL + w] = 0.0;
  }
  std::copy(y_.begin(), y_.end(), N_VGetArrayPointer(cv_->y));
  before_ = stats();
  if (erk_)
    cvCheck(ERKStepReset(cv_->mem, t_s_, cv_->y), "ERKStepReset");
  else
    cvCheck(CVodeReInit(cv_->mem, t_s_, cv_->y), "CVodeReInit");
  need_restart_ = false;
  ++reinits_;
}

void DriveOde::advance(double t_end_s) {
  if (std::abs(y_[kThetaL]) > kMaxIntegratedAngle_rad ||
      std::abs(y_[kThetaR]) > kMaxIntegratedAngle_rad) {
    need_restart_ = true;
  }
  if (need_restart_) restart();
  sunrealtype t_reached = t_s_;
  if (erk_) {
    cvCheck(ERKStepSetStopTime(cv_->mem, t_end_s), "ERKStepSetStopTime");
    cvCheck(ERKStepEvolve(cv_->mem, t_end_s, cv_->y, &t_reached, ARK_NORMAL), "ERKStepEvolve");
  } else {
    cvCheck(CVodeSetStopTime(cv_->mem, t_end_s), "CVodeSetStopTime");
    cvCheck(CVode(cv_->mem, t_end_s, cv_->y, &t_reached, CV_NORMAL), "CVode");
  }
  const double* y = N_VGetArrayPointer(cv_->y);
  std::copy(y, y + kSize, y_.begin());
  t_s_ = t_end_s;
}

void DriveOde::stopAt(double t_s) {
  y_[kOmegaL] = y_[kOmegaR] = 0.0;
  y_[kDx] = y_[kDy] = y_[kDvx] = y_[kDvy] = 0.0;
  in_ = DriveInputs{};
  t_s_ = t_s;
  need_restart_ = true;
}

DriveOdeStats DriveOde::stats() const {
  DriveOdeStats s;
  if (erk_) {
    // ERKStepReset keeps its counters, so they are totals already.
    cvCheck(ERKStepGetNumSteps(cv_->mem, &s.steps), "ERKStepGetNumSteps");
    cvCheck(ERKStepGetNumRhsEvals(cv_->mem, &s.rhs_evals), "ERKStepGetNumRhsEvals");
    cvCheck(ERKStepGetNumErrTestFails(cv_->mem, &s.error_test_fails), "ERKStepGetNumErrTestFails");
    s.reinits = reinits_;
    return s;
  }
  cvCheck(CVodeGetNumSteps(cv_->mem, &s.steps), "CVodeGetNumSteps");
  cvCheck(CVodeGetNumRhsEvals(cv_->mem, &s.rhs_evals), "CVodeGetNumRhsEvals");
  cvCheck(CVodeGetNumErrTestFails(cv_->mem, &s.error_test_fails), "CVodeGetNumErrTestFails");
  cvCheck(CVodeGetNonlinSolvStats(cv_->mem, &s.nonlin_iters, &s.nonlin_conv_fails),
          "CVodeGetNonlinSolvStats");
  s.steps += before_.steps;
  s.rhs_evals += before_.rhs_evals;
  s.error_test_fails += before_.error_test_fails;
  s.nonlin_iters += before_.nonlin_iters;
  s.nonlin_conv_fails += before_.nonlin_conv_fails;
  s.reinits = reinits_;
  return s;
}

}  // namespace ab
