// Accuracy and cost of the CVODE drive dynamics at the simulator's tolerances, against a 1e-11
// reference on a hard input sequence: the error bounds documented in sim/world/drive_ode.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "robot/rng/rng.hpp"
#include "sim/world/drive_ode.hpp"

namespace ab {
namespace {

constexpr double kStep_s = 0.016;

struct StepInputs {
  DriveInputs in;
  bool jump = false;
};

// 10 s of the worst the episode can give: both wheel commands redrawn over the full speed
// range every control step (two physics steps), so the acceleration clamp switches on and off
// inside steps; the torso forcing redrawn every 0.1 s (2 N std); a base acceleration that moves
// every step without a jump.
std::vector<StepInputs> hardInputs() {
  Rng rng(42);
  std::vector<StepInputs> seq;
  DriveInputs in;
  long next_forcing = 0;
  for (long i = 0; i < 625; ++i) {
    const double t0_s = static_cast<double>(i) * kStep_s;
    StepInputs s;
    if (i % 2 == 0) {
      in.cmd_left_rad_s = rng.uniform(-10.0, 10.0);
      in.cmd_right_rad_s = rng.uniform(-10.0, 10.0);
      s.jump = true;
    }
    if (t0_s / 0.1 + 1e-9 >= static_cast<double>(next_forcing)) {
      in.force_x_n = 2.0 * rng.normal();
      in.force_y_n = 2.0 * rng.normal();
      next_forcing = static_cast<long>(std::floor(t0_s / 0.1 + 1e-9)) + 1;
      s.jump = true;
    }
    in.base_accel_x_m_s2 = 0.5 * std::sin(0.7 * t0_s) + 0.05 * rng.normal();
    in.base_accel_y_m_s2 = 0.3 * std::cos(1.3 * t0_s) + 0.05 * rng.normal();
    s.in = in;
    seq.push_back(s);
  }
  return seq;
}

// The built-in store's wheels (left lag 0.6 s and a sixth of the acceleration speeding up, right
// 0.1 s) and the default sway.
RobotParams seedRobot() {
  RobotParams r;
  r.wheels.tau_left_s = 0.6;
  r.wheels.tau_right_s = 0.1;
  r.wheels.accel_share_left = 1.0 / 6.0;
  return r;
}

struct Trajectory {
  std::vector<double> speed_rad_s, angle_rad, sway_m;  // both wheels / axes, every step
  DriveOdeStats stats;
};

Trajectory integrate(const std::vector<StepInputs>& seq, const DriveOdeSettings& settings) {
  DriveOde ode(seedRobot(), settings);
  Trajectory tr;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    ode.setInputs(seq[i].in, seq[i].jump);
    ode.advance(static_cast<double>(i + 1) * kStep_s);
    for (int k = 0; k < 2; ++k) {
      tr.speed_rad_s.push_back(ode.wheelSpeed(k));
      tr.angle_rad.push_back(ode.wheelAngle(k));
    }
    tr.sway_m.push_back(ode.swayX());
    tr.sway_m.push_back(ode.swayY());
  }
  tr.stats = ode.stats();
  return tr;
}

// CVODE's Adams method far tighter than either integrator runs (the explicit ERKStep cannot reach
// 1e-11: its steps shrink to the minimum).
DriveOdeSettings referenceSettings() {
  DriveOdeSettings s = driveOdeSettings(DriveIntegrator::CvodeAdams);
  s.rel_tol = 1e-11;
  s.abs_tol_speed_rad_s = 1e-11;
  s.abs_tol_angle_rad = 1e-12;
  s.abs_tol_sway_m = 1e-12;
  s.abs_tol_sway_rate_m_s = 1e-11;
  s.max_steps = 1000000;
  return s;
}

double maxError(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

// The worst speed, angle and sway errors of `tr` against `ref`, checked against the documented
// bounds (6e-4 rad/s, 2e-4 rad of wheel angle, 0.2 mm of sway) and printed under `name`.
void expectWithinDocumentedErrors(const Trajectory& tr, const Trajectory& ref, const char* name) {
  const double speed = maxError(tr.speed_rad_s, ref.speed_rad_s);
  const double angle = maxError(tr.angle_rad, ref.angle_rad);
  const double sway = maxError(tr.sway_m, ref.sway_m);
  EXPECT_LT(speed, 6e-4) << name;
  EXPECT_LT(angle, 2e-4) << name;
  EXPECT_LT(sway, 2e-4) << name;
  std::printf("%s: %.2e rad/s, %.2e rad, %.2e m\n", name, speed, angle, sway);
}

// CVODE's Adams method at its rel_tol 1e-5. Measured now: 7.2e-5 rad/s, 1.4e-4 rad, 0.18 mm.
TEST(SimDriveOdeAccuracy, CvodeAdamsStaysWithinTheDocumentedErrors) {
  const std::vector<StepInputs> seq = hardInputs();
  expectWithinDocumentedErrors(integrate(seq, driveOdeSettings(DriveIntegrator::CvodeAdams)),
                               integrate(seq, referenceSettings()), "cvode");
}

// Stepping the Adams history across the kinks instead of restarting there loses accuracy in
// the wheel angles (the drive_ode.cpp comment: 10-100x).
TEST(SimDriveOdeAccuracy, RestartingAtJumpsKeepsTheWheelAnglesAccurate) {
  const std::vector<StepInputs> seq = hardInputs();
  const Trajectory ref = integrate(seq, referenceSettings());
  const DriveOdeSettings adams = driveOdeSettings(DriveIntegrator::CvodeAdams);
  DriveOdeSettings no_restart = adams;
  no_restart.restart_on_jumps = false;
  const double with = maxError(integrate(seq, adams).angle_rad, ref.angle_rad);
  const double without = maxError(integrate(seq, no_restart).angle_rad, ref.angle_rad);
  EXPECT_GT(without, 3.0 * with) << "with " << with << " without " << without;
}

// One ReInit per step flagged as a jump, and the cost stays where the comment puts it (5.2
// internal steps per physics step here, where nearly every step restarts; ~4 in an episode):
// more than 8 would mean restarts or failures where there should be none.
TEST(SimDriveOdeAccuracy, CostMatchesTheRestartSchedule) {
  const std::vector<StepInputs> seq = hardInputs();
  const DriveOdeStats st = integrate(seq, driveOdeSettings(DriveIntegrator::CvodeAdams)).stats;
  const long jumps =
      std::count_if(seq.begin(), seq.end(), [](const StepInputs& s) { return s.jump; });
  EXPECT_EQ(st.reinits, jumps);
  const double n = static_cast<double>(seq.size());
  EXPECT_GT(static_cast<double>(st.steps) / n, 1.0);
  EXPECT_LT(static_cast<double>(st.steps) / n, 8.0);
  EXPECT_GE(st.nonlin_iters, st.steps);  // every accepted step needs at least one iteration
  EXPECT_GT(st.rhs_evals, st.nonlin_iters);
  EXPECT_EQ(st.nonlin_conv_fails, 0);  // the system is not stiff at this step size
}

// The default, ARKODE's explicit third-order pair with a relative tolerance of 1e-6 (at CVODE's
// 1e-5 the wheel angles miss their bound: 3.0e-4 rad), stays within the same documented bounds
// (measured: 4.6e-5 rad/s, 1.2e-4 rad, 0.03 mm), restarting (ERKStepReset) exactly where CVODE
// does, at ~2.6 internal steps per physics step on these inputs (1.0 on the benchmark's): a
// one-step method has no order to ramp up after a restart.
TEST(SimDriveOdeAccuracy, DefaultArkodeErk3StaysWithinTheDocumentedErrors) {
  const std::vector<StepInputs> seq = hardInputs();
  const Trajectory ref = integrate(seq, referenceSettings());
  const DriveOdeSettings erk;
  ASSERT_EQ(erk.integrator, DriveIntegrator::ArkodeErk3);
  EXPECT_EQ(driveOdeSettings(DriveIntegrator::ArkodeErk3).rel_tol, erk.rel_tol);
  const Trajectory tr = integrate(seq, erk);
  expectWithinDocumentedErrors(tr, ref, "erk3");
  const long jumps =
      std::count_if(seq.begin(), seq.end(), [](const StepInputs& s) { return s.jump; });
  EXPECT_EQ(tr.stats.reinits, jumps);
  EXPECT_EQ(tr.stats.nonlin_iters, 0);
  const double n = static_cast<double>(seq.size());
  EXPECT_GE(static_cast<double>(tr.stats.steps) / n, 1.0);  // never more than one stop time
  EXPECT_LT(static_cast<double>(tr.stats.steps) / n, 3.0);
  std::printf("erk3: %.2f steps per physics step\n", static_cast<double>(tr.stats.steps) / n);
}

}  // namespace
}  // namespace ab
