// CVODE (and ARKODE) failures in the drive dynamics: each one throws a std::runtime_error that
// names the solver function and its flag (the episode turns it into a status=error row), never
// NaNs.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "sim/world/drive_ode.hpp"
#include "sim/world/sim_world.hpp"
#include "tests/support/store_fixture.hpp"

namespace ab {
namespace {

// The text of the std::runtime_error that `f` throws, or "" if it throws nothing.
template <typename F>
std::string errorText(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

RobotParams quietRobot() {
  RobotParams r;
  r.noise_enabled = false;  // no sway: only the wheels
  return r;
}

// One internal step allowed: reaching a stop time 1 s away from rest needs more, so CVode
// returns CV_TOO_MUCH_WORK (-1) and says that mxstep steps were taken.
TEST(SimDriveOdeFailure, TooManyStepsNamesCVodeAndItsFlag) {
  DriveOdeSettings settings = driveOdeSettings(DriveIntegrator::CvodeAdams);
  settings.max_steps = 1;
  DriveOde ode(quietRobot(), settings);
  ode.setInputs({.cmd_left_rad_s = 5.0, .cmd_right_rad_s = 5.0}, true);
  const std::string text = errorText([&] { ode.advance(1.0); });
  EXPECT_EQ(text.rfind("CVODE: CVode failed with CV_TOO_MUCH_WORK (-1): ", 0), 0u) << text;
  EXPECT_NE(text.find("mxstep"), std::string::npos) << text;
}

// ARKODE's ERKStep reports the same way, under its own names.
TEST(SimDriveOdeFailure, ArkodeTooManyStepsNamesErkStepAndItsFlag) {
  DriveOdeSettings settings;  // the default integrator
  settings.max_steps = 1;
  DriveOde ode(quietRobot(), settings);
  ode.setInputs({.cmd_left_rad_s = 5.0, .cmd_right_rad_s = 5.0}, true);
  const std::string text = errorText([&] { ode.advance(1.0); });
  EXPECT_EQ(text.rfind("ARKODE: ERKStepEvolve failed with ARK_TOO_MUCH_WORK (-1): ", 0), 0u)
      << text;
}

// The same settings with enough steps succeed: the failure above is the step limit alone.
TEST(SimDriveOdeFailure, DefaultStepLimitReachesTheStopTime) {
  DriveOde ode(quietRobot());
  ode.setInputs({.cmd_left_rad_s = 5.0, .cmd_right_rad_s = 5.0}, true);
  EXPECT_EQ(errorText([&] { ode.advance(1.0); }), "");
  EXPECT_GT(ode.wheelSpeed(0), 0.0);
}

// A NaN command makes the right-hand side non-finite at the first call after the restart:
// CV_FIRST_RHSFUNC_ERR (-9) / ARK_FIRST_RHSFUNC_ERR instead of NaN wheel speeds.
TEST(SimDriveOdeFailure, NonFiniteCommandIsARightHandSideFailure) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DriveOde cvode(quietRobot(), driveOdeSettings(DriveIntegrator::CvodeAdams));
  cvode.setInputs({.cmd_left_rad_s = nan, .cmd_right_rad_s = 1.0}, true);
  const std::string text = errorText([&] { cvode.advance(0.016); });
  EXPECT_EQ(text.rfind("CVODE: CVode failed with CV_FIRST_RHSFUNC_ERR (-9)", 0), 0u) << text;
  DriveOde erk(quietRobot());
  erk.setInputs({.cmd_left_rad_s = nan, .cmd_right_rad_s = 1.0}, true);
  const std::string erk_text = errorText([&] { erk.advance(0.016); });
  // An explicit method cannot retry a failed right-hand side with a smaller step: ARKODE calls it
  // unrecoverable.
  EXPECT_EQ(erk_text.rfind("ARKODE: ERKStepEvolve failed with ARK_RHSFUNC_FAIL (-8)", 0), 0u)
      << erk_text;
}

// A stop time behind the current time is refused (CV_ILL_INPUT / ARK_ILL_INPUT, -22) once the
// integrator has stepped.
TEST(SimDriveOdeFailure, StopTimeInThePastIsIllegalInput) {
  DriveOde cvode(quietRobot(), driveOdeSettings(DriveIntegrator::CvodeAdams));
  cvode.setInputs({.cmd_left_rad_s = 1.0, .cmd_right_rad_s = 1.0}, true);
  cvode.advance(0.016);
  const std::string text = errorText([&] { cvode.advance(0.008); });
  EXPECT_EQ(text.rfind("CVODE: CVodeSetStopTime failed with CV_ILL_INPUT (-22)", 0), 0u) << text;
  DriveOde erk(quietRobot());
  erk.setInputs({.cmd_left_rad_s = 1.0, .cmd_right_rad_s = 1.0}, true);
  erk.advance(0.016);
  const std::string erk_text = errorText([&] { erk.advance(0.008); });
  EXPECT_EQ(erk_text.rfind("ARKODE: ERKStep", 0), 0u) << erk_text;
  EXPECT_NE(erk_text.find("ARK_ILL_INPUT (-22)"), std::string::npos) << erk_text;
}

// From a scenario: a wheel lag of 1 ns (valid to the schema: it is positive) makes the wheel
// equation so stiff that CVODE's Adams with fixed-point iteration converges only for steps of
// ~tau: the 20000 steps allowed cover ~1e-5 s, not a 16 ms physics step, so CVode runs out of
// steps (it shrinks the step on each convergence failure, so the failure is the step count), and
// the simulator throws instead of going on. The default ERKStep crosses it: the acceleration
// limit bounds the wheel's derivative, and within tau x limit of the command the explicit
// steps' overshoot is far below the tolerance, so the wheel simply follows its limit.
TEST(SimDriveOdeFailure, AbsurdWheelLagStopsCvodeWithItsErrorAndNotErkStep) {
  for (const DriveIntegrator integrator :
       {DriveIntegrator::CvodeAdams, DriveIntegrator::ArkodeErk3}) {
    Scenario s = referenceStoreScenario();
    s.robot.noise_enabled = false;
    s.robot.wheels.tau_left_s = 1e-9;
    s.sim.drive_integrator = integrator;
    SimWorld sim(s, fixtureSetup(s, 1));
    sim.command({0.5, 0.5});
    const std::string text = errorText([&] {
      for (int i = 0; i < 60; ++i) sim.step();  // ~1 s
    });
    if (integrator == DriveIntegrator::CvodeAdams) {
      EXPECT_EQ(text.rfind("CVODE: CVode failed with CV_TOO_MUCH_WORK (-1): ", 0), 0u) << text;
    } else {
      EXPECT_EQ(text, "");
      EXPECT_NEAR(sim.truth().wheel_left_rad_s, 0.5, 1e-4);  // the tolerances allow ~1e-5
    }
  }
}

}  // namespace
}  // namespace ab
