// The odometry motion model: noise-free steps move a particle exactly by the odometry's relative
// motion (also the few-millimetre drift of an in-place turn), and the sampled noise has the
// variances the alphas give, from the net turn only (a sideways or backward step is not a turn).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robot/mapping/motion_model.hpp"

namespace ab {
namespace {

LocalizationParams noiseless() {
  LocalizationParams p;
  p.alpha1 = p.alpha2 = p.alpha3 = p.alpha4 = 0.0;
  return p;
}

void expectPose(const Pose2& a, const Pose2& b) {
  EXPECT_NEAR(a.x_m, b.x_m, 1e-12);
  EXPECT_NEAR(a.y_m, b.y_m, 1e-12);
  EXPECT_NEAR(wrapAngle(a.yaw_rad - b.yaw_rad), 0.0, 1e-12);
}

// Mean and standard deviation of n samples of f().
template <class F>
std::pair<double, double> moments(int n, F f) {
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = f();
    sum += v;
    sum_sq += v * v;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(sum_sq / n - mean * mean)};
}

TEST(MappingMotionModel, NoiselessStepIsTheOdometrysRelativeMotion) {
  const LocalizationParams p = noiseless();
  Rng rng(1);
  const Pose2 particle{-3.0, 0.5, 2.0};
  // A drive, a backward drive, and an in-place turn of 0.1 rad that drifted 6 mm sideways (the
  // last is what amcl's model, zeroing rot1 below 1 cm, moves along the old heading instead).
  const Pose2 steps[][2] = {
      {{1.0, 2.0, 0.3}, {1.5, 2.4, -0.2}},
      {{0.0, 0.0, 0.0}, {-0.2, 0.01, 0.05}},
      {{2.0, 1.0, 1.0}, {2.0 - 0.006 * std::sin(1.0), 1.0 + 0.006 * std::cos(1.0), 1.1}}};
  for (const auto& s : steps) {
    const Pose2 moved = sampleMotion(particle, decomposeOdometry(s[0], s[1]), p, rng);
    expectPose(moved, particle.compose(s[0].between(s[1])));
  }
}

TEST(MappingMotionModel, DecomposesIntoRotateTranslateRotate) {
  const OdometryStep s = decomposeOdometry({1.0, 2.0, 0.3}, {1.5, 2.4, -0.2});
  EXPECT_NEAR(s.trans_m, std::hypot(0.5, 0.4), 1e-12);
  EXPECT_NEAR(s.rot1_rad, std::atan2(0.4, 0.5) - 0.3, 1e-12);
  EXPECT_NEAR(s.turn_rad(), -0.5, 1e-12);
  const OdometryStep back = decomposeOdometry({0, 0, 0}, {-0.3, 0.0, 0.0});
  EXPECT_NEAR(std::abs(back.rot1_rad), std::numbers::pi, 1e-12);
  EXPECT_NEAR(back.turn_rad(), 0.0, 1e-12);
}

TEST(MappingMotionModel, TurnNoiseScalesWithTheNetTurn) {
  LocalizationParams p = noiseless();
  p.alpha1 = 0.04;  // heading std = 0.2 * turn
  Rng rng(3);
  const Pose2 start{0.0, 0.0, 0.0};
  const OdometryStep turn = decomposeOdometry(start, {0.0, 0.0, 0.5});
  const auto [mean, sd] = moments(20000, [&] { return sampleMotion(start, turn, p, rng).yaw_rad; });
  EXPECT_NEAR(mean, 0.5, 0.003);
  EXPECT_NEAR(sd, 0.1, 0.003);
  // The same net turn with a 2 cm sideways drift (rot1 = pi/2, rot2 = 0.5 - pi/2): amcl's model
  // would draw heading noise for both rotations, std 0.2 * hypot(pi/2, 1.07) = 0.38 rad; here it
  // stays 0.1.
  const OdometryStep drift = decomposeOdometry(start, {0.0, 0.02, 0.5});
  const auto [m2, sd2] = moments(20000, [&] { return sampleMotion(start, drift, p, rng).yaw_rad; });
  EXPECT_NEAR(m2, 0.5, 0.003);
  EXPECT_NEAR(sd2, 0.1, 0.003);
}

TEST(MappingMotionModel, DriveNoiseHasTheAlphasVariances) {
  LocalizationParams p = noiseless();
  p.alpha2 = 0.0025;  // heading std = 0.05 * trans
  p.alpha3 = 0.04;    // distance std = 0.2 * trans
  Rng rng(5);
  const Pose2 start{0.0, 0.0, 0.0};
  // Backwards 1 m: rot1 = pi, which must not count as a half turn.
  const OdometryStep back = decomposeOdometry(start, {-1.0, 0.0, 0.0});
  const auto [mx, sx] = moments(20000, [&] { return sampleMotion(start, back, p, rng).x_m; });
  EXPECT_NEAR(mx, -1.0, 0.005);
  EXPECT_NEAR(sx, 0.2, 0.005);
  const auto [my, sy] = moments(20000, [&] { return sampleMotion(start, back, p, rng).yaw_rad; });
  EXPECT_NEAR(my, 0.0, 0.002);
  EXPECT_NEAR(sy, 0.05, 0.002);
  // The direction of travel errs by half the heading error: lateral std 1 m * 0.025.
  const auto [ml, sl] = moments(20000, [&] { return sampleMotion(start, back, p, rng).y_m; });
  EXPECT_NEAR(ml, 0.0, 0.002);
  EXPECT_NEAR(sl, 0.025, 0.002);
}

}  // namespace
}  // namespace ab
