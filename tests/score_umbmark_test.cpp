// Tests for sim/score/umbmark: the formulas on hand-made return errors, and recovery of known
// E_d and E_b from a deterministic kinematic simulation of the square runs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "robot/geom/pose2.hpp"
#include "sim/score/umbmark.hpp"

namespace ab {
namespace {

constexpr double kSide_m = 4.0;
constexpr double kTrack_m = 0.4044;

// A differential-drive model: wheel distance = encoder distance × scale, heading from the track.
struct Kinematics {
  double left_scale = 1.0;
  double right_scale = 1.0;
  double track_m = kTrack_m;
};

// Exact motion for constant wheel increments (a circular arc), so the step size cannot bias
// the result.
void integrate(Pose2& p, double left_m, double right_m, double track_m) {
  const double ds = 0.5 * (left_m + right_m), dth = (right_m - left_m) / track_m;
  if (dth == 0.0) {
    p.x_m += ds * std::cos(p.yaw_rad);
    p.y_m += ds * std::sin(p.yaw_rad);
  } else {
    const double rho = ds / dth;
    p.x_m += rho * (std::sin(p.yaw_rad + dth) - std::sin(p.yaw_rad));
    p.y_m -= rho * (std::cos(p.yaw_rad + dth) - std::cos(p.yaw_rad));
  }
  p.yaw_rad += dth;  // unwrapped: no branch cut inside the simulation
}

// One square run. The robot drives it perfectly as its odometry (model `belief`) sees it: it
// picks encoder increments so that its believed wheel distances make an exact L × L square
// with 90° on-the-spot turns. The true robot (model `truth`) executes those encoder increments.
// Returns ε = true end − odometry end.
Eigen::Vector2d squareRun(bool clockwise, const Kinematics& belief, const Kinematics& truth) {
  constexpr int kSteps = 50;
  Pose2 odom, real;
  auto step = [&](double believed_left_m, double believed_right_m) {
    const double enc_left = believed_left_m / belief.left_scale;
    const double enc_right = believed_right_m / belief.right_scale;
    integrate(odom, believed_left_m, believed_right_m, belief.track_m);
    integrate(real, enc_left * truth.left_scale, enc_right * truth.right_scale, truth.track_m);
  };
  const double turn_sign = clockwise ? -1.0 : 1.0;  // right turns are negative yaw
  const double wheel_turn_m = 0.5 * belief.track_m * (std::numbers::pi / 2.0);
  for (int leg = 0; leg < 4; ++leg) {
    for (int k = 0; k < kSteps; ++k) step(kSide_m / kSteps, kSide_m / kSteps);
    for (int k = 0; k < kSteps; ++k)
      step(-turn_sign * wheel_turn_m / kSteps, turn_sign * wheel_turn_m / kSteps);
  }
  EXPECT_NEAR(odom.x_m, 0.0, 1e-12);  // the odometry believes it came home
  EXPECT_NEAR(odom.y_m, 0.0, 1e-12);
  return {real.x_m - odom.x_m, real.y_m - odom.y_m};
}

// True kinematics for E_d = D_R/D_L with the mean diameter kept, and E_b = true/nominal track.
Kinematics trueKinematics(double ed, double eb) {
  return {2.0 / (ed + 1.0), 2.0 * ed / (ed + 1.0), eb * kTrack_m};
}

UmbmarkResult runUmbmark(const Kinematics& belief, const Kinematics& truth) {
  // Five runs each way as in the paper; the model is deterministic, so they agree.
  std::vector<Eigen::Vector2d> cw, ccw;
  for (int run = 0; run < 5; ++run) {
    cw.push_back(squareRun(true, belief, truth));
    ccw.push_back(squareRun(false, belief, truth));
  }
  return umbmark(cw, ccw, kSide_m, belief.track_m);
}

TEST(Umbmark, RecoversInjectedEdAndEbFromKinematicSimulation) {
  const double ed = 1.002, eb = 1.01;
  const UmbmarkResult r = runUmbmark(Kinematics{}, trueKinematics(ed, eb));
  // A simulated check recovers them to about 0.1 %; this asks for 10 % of the injected deviation.
  EXPECT_NEAR(r.ed, ed, 1e-3 * ed);
  EXPECT_NEAR(r.eb, eb, 1e-3 * eb);
  EXPECT_NEAR(r.ed - 1.0, ed - 1.0, 0.1 * (ed - 1.0));
  EXPECT_NEAR(r.eb - 1.0, eb - 1.0, 0.1 * (eb - 1.0));
  // Signs: a larger right wheel bends the legs left (β > 0), a wide track under-turns (α > 0).
  EXPECT_GT(r.beta_deg, 0.0);
  EXPECT_GT(r.alpha_deg, 0.0);
  EXPECT_GT(r.radius_m, 0.0);
  // The corrections approach the true wheel scales and track (to 10 % of their deviations).
  const Kinematics t = trueKinematics(ed, eb);
  EXPECT_NEAR(r.c_left, t.left_scale, 0.1 * std::abs(t.left_scale - 1.0));
  EXPECT_NEAR(r.c_right, t.right_scale, 0.1 * std::abs(t.right_scale - 1.0));
  EXPECT_NEAR(r.track_corrected_m, t.track_m, 0.1 * std::abs(t.track_m - kTrack_m));
  RecordProperty("ed_estimate", std::to_string(r.ed));
  RecordProperty("eb_estimate", std::to_string(r.eb));
}

TEST(Umbmark, OppositeErrorsGiveOppositeSigns) {
  const double ed = 0.998, eb = 0.99;
  const UmbmarkResult r = runUmbmark(Kinematics{}, trueKinematics(ed, eb));
  EXPECT_NEAR(r.ed - 1.0, ed - 1.0, 0.1 * std::abs(ed - 1.0));
  EXPECT_NEAR(r.eb - 1.0, eb - 1.0, 0.1 * std::abs(eb - 1.0));
  EXPECT_LT(r.beta_deg, 0.0);
  EXPECT_LT(r.alpha_deg, 0.0);
  EXPECT_LT(r.radius_m, 0.0);
}

TEST(Umbmark, CorrectionReducesSystematicError) {
  // Borenstein & Feng report an order-of-magnitude reduction of E_max,syst after correction.
  const Kinematics truth = trueKinematics(1.002, 1.01);
  const UmbmarkResult before = runUmbmark(Kinematics{}, truth);
  const Kinematics corrected{before.c_left, before.c_right, before.track_corrected_m};
  const UmbmarkResult after = runUmbmark(corrected, truth);
  EXPECT_GT(before.emax_syst_m, 0.1);
  EXPECT_LT(after.emax_syst_m, 0.1 * before.emax_syst_m);
  RecordProperty("emax_before_m", std::to_string(before.emax_syst_m));
  RecordProperty("emax_after_m", std::to_string(after.emax_syst_m));
}

TEST(Umbmark, SecondPassRemovesTheFirstOrderResidual) {
  // One pass leaves ~5 % of each deviation (second-order terms); UMBmark again with the
  // corrected odometry, applied on top, recovers both to 0.1 % of their deviations.
  const double ed = 1.002, eb = 1.01;
  const Kinematics truth = trueKinematics(ed, eb);
  OdometryCalibration cal{1.0, 1.0, kTrack_m};
  for (int pass = 0; pass < 2; ++pass) {
    const UmbmarkResult r =
        runUmbmark(Kinematics{cal.left_scale, cal.right_scale, cal.track_m}, truth);
    cal = applyUmbmark(cal, r);
  }
  EXPECT_NEAR(cal.right_scale / cal.left_scale - 1.0, ed - 1.0, 1e-3 * (ed - 1.0));
  EXPECT_NEAR(cal.track_m / kTrack_m - 1.0, eb - 1.0, 1e-3 * (eb - 1.0));
}

TEST(Umbmark, HandMadeFirstOrderErrors) {
  // ε for a pure turn shortfall α and a pure leg bend β, as umbmark.cpp derives them:
  // cw (−2L(α+β), −2L(α+β)), ccw (−2L(α−β), 2L(α−β)).
  const double alpha = 0.01, beta = 0.004, L = kSide_m;
  const std::vector<Eigen::Vector2d> cw = {{-2 * L * (alpha + beta), -2 * L * (alpha + beta)}};
  const std::vector<Eigen::Vector2d> ccw = {{-2 * L * (alpha - beta), 2 * L * (alpha - beta)}};
  const UmbmarkResult r = umbmark(cw, ccw, L, kTrack_m);
  const double deg = 180.0 / std::numbers::pi;
  EXPECT_NEAR(r.alpha_deg, alpha * deg, 1e-12);
  EXPECT_NEAR(r.beta_deg, beta * deg, 1e-12);
  EXPECT_NEAR(r.r_cw_m, std::sqrt(2.0) * 2 * L * (alpha + beta), 1e-12);
  EXPECT_NEAR(r.r_ccw_m, std::sqrt(2.0) * 2 * L * (alpha - beta), 1e-12);
  EXPECT_DOUBLE_EQ(r.emax_syst_m, r.r_cw_m);
  const double R = (L / 2) / std::sin(beta / 2);
  EXPECT_NEAR(r.radius_m, R, 1e-9 * R);
  EXPECT_NEAR(r.ed, (R + kTrack_m / 2) / (R - kTrack_m / 2), 1e-12);
  EXPECT_NEAR(r.eb, 90.0 / (90.0 - alpha * deg), 1e-12);
  EXPECT_NEAR(r.c_left, 2.0 / (r.ed + 1.0), 1e-15);
  EXPECT_NEAR(r.c_right, 2.0 / (1.0 / r.ed + 1.0), 1e-15);
  EXPECT_NEAR(r.c_right / r.c_left, r.ed, 1e-12);  // ratio restores D_R/D_L …
  EXPECT_NEAR(r.c_left + r.c_right, 2.0, 1e-12);   // … and the mean distance is kept
  EXPECT_NEAR(r.track_corrected_m, r.eb * kTrack_m, 1e-15);
}

TEST(Umbmark, CentresOfGravityAreMeans) {
  const std::vector<Eigen::Vector2d> cw = {{0.1, 0.2}, {0.3, 0.0}, {0.2, 0.1}};
  const std::vector<Eigen::Vector2d> ccw = {{-0.4, 0.0}, {0.0, 0.3}};
  const UmbmarkResult r = umbmark(cw, ccw, kSide_m, kTrack_m);
  EXPECT_NEAR(r.cg_cw_m.x(), 0.2, 1e-15);
  EXPECT_NEAR(r.cg_cw_m.y(), 0.1, 1e-15);
  EXPECT_NEAR(r.cg_ccw_m.x(), -0.2, 1e-15);
  EXPECT_NEAR(r.cg_ccw_m.y(), 0.15, 1e-15);
  EXPECT_NEAR(r.alpha_deg, 0.0, 1e-12);  // x_cw + x_ccw = 0
}

TEST(Umbmark, NoErrorIsNominal) {
  const std::vector<Eigen::Vector2d> zero = {{0.0, 0.0}};
  const UmbmarkResult r = umbmark(zero, zero, kSide_m, kTrack_m);
  EXPECT_EQ(r.ed, 1.0);
  EXPECT_EQ(r.eb, 1.0);
  EXPECT_EQ(r.c_left, 1.0);
  EXPECT_EQ(r.c_right, 1.0);
  EXPECT_EQ(r.track_corrected_m, kTrack_m);
  EXPECT_EQ(r.emax_syst_m, 0.0);
  EXPECT_TRUE(std::isinf(r.radius_m));
}

TEST(Umbmark, BadInputThrows) {
  const std::vector<Eigen::Vector2d> one = {{0.0, 0.0}};
  EXPECT_THROW(umbmark({}, one, kSide_m, kTrack_m), std::invalid_argument);
  EXPECT_THROW(umbmark(one, {}, kSide_m, kTrack_m), std::invalid_argument);
  EXPECT_THROW(umbmark(one, one, 0.0, kTrack_m), std::invalid_argument);
  EXPECT_THROW(umbmark(one, one, kSide_m, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ab
