// Tests for sim/score/ate: rigid 2D alignment and ATE on hand-computed trajectories.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "sim/score/ate.hpp"

namespace ab {
namespace {

// A curved, non-symmetric path: a quarter circle of radius 3 followed by a straight leg.
std::vector<Pose2> curvedPath() {
  std::vector<Pose2> p;
  for (int k = 0; k <= 20; ++k) {
    const double a = 0.5 * std::numbers::pi * k / 20.0;
    p.push_back({3.0 * std::sin(a), 3.0 - 3.0 * std::cos(a), a});
  }
  for (int k = 1; k <= 10; ++k) p.push_back({3.0, 3.0 + 0.2 * k, 0.5 * std::numbers::pi});
  return p;
}

TEST(Ate, StraightLineWithConstantOffsetIsZero) {
  std::vector<Pose2> truth, est;
  for (int k = 0; k < 11; ++k) {
    truth.push_back({0.5 * k, 0.0, 0.0});
    est.push_back({0.5 * k + 0.1, 0.2, 0.0});
  }
  const AteResult r = ate2D(truth, est);
  EXPECT_NEAR(r.rmse_m, 0.0, 1e-12);
  EXPECT_NEAR(r.alignment.yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(r.alignment.tx_m, -0.1, 1e-12);
  EXPECT_NEAR(r.alignment.ty_m, -0.2, 1e-12);
  EXPECT_EQ(r.count, 11u);
}

TEST(Ate, RotatedTranslatedCopyIsZeroAndAlignmentInvertsIt) {
  const std::vector<Pose2> truth = curvedPath();
  const Pose2 g{1.5, -2.0, 0.7};  // estimate = g ∘ truth
  std::vector<Pose2> est;
  for (const Pose2& p : truth) est.push_back(g.compose(p));
  const AteResult r = ate2D(truth, est);
  EXPECT_NEAR(r.rmse_m, 0.0, 1e-9);
  const Pose2 inv = g.inverse();  // the alignment must undo g
  EXPECT_NEAR(r.alignment.yaw_rad, inv.yaw_rad, 1e-12);
  EXPECT_NEAR(r.alignment.tx_m, inv.x_m, 1e-9);
  EXPECT_NEAR(r.alignment.ty_m, inv.y_m, 1e-9);
  const Pose2 back = r.alignment.apply(est[7]);
  EXPECT_NEAR(back.x_m, truth[7].x_m, 1e-9);
  EXPECT_NEAR(back.y_m, truth[7].y_m, 1e-9);
  EXPECT_NEAR(back.yaw_rad, truth[7].yaw_rad, 1e-9);
  EXPECT_NEAR(ateRmse2D(truth, est), 0.0, 1e-9);
}

TEST(Ate, SymmetricNoiseKeepsIdentityAndGivesItsRms) {
  // Offsets ±d perpendicular to a line, symmetric so that no rotation or shift reduces them:
  // the centred cross product Σ a×b is 1.5d − 0.5d + 0.5d − 1.5d = 0. ATE = d.
  const double d = 0.03;
  const std::vector<Pose2> truth = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  const std::vector<Pose2> est = {{0, d, 0}, {1, -d, 0}, {2, -d, 0}, {3, d, 0}};
  const AteResult r = ate2D(truth, est);
  EXPECT_NEAR(r.alignment.yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(r.alignment.tx_m, 0.0, 1e-12);
  EXPECT_NEAR(r.alignment.ty_m, 0.0, 1e-12);
  EXPECT_NEAR(r.rmse_m, d, 1e-12);
}

TEST(Ate, MirrorImageIsNotFittedByAReflection) {
  // The alignment is a proper rotation: a mirrored L-shape cannot be fitted exactly.
  const std::vector<Pose2> truth = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}};
  const std::vector<Pose2> est = {{0, 0, 0}, {2, 0, 0}, {2, -1, 0}};
  EXPECT_GT(ateRmse2D(truth, est), 0.1);
}

TEST(Ate, DegenerateInputs) {
  // Empty: nothing measured.
  const AteResult empty = ate2D({}, {});
  EXPECT_TRUE(std::isnan(empty.rmse_m));
  EXPECT_EQ(empty.count, 0u);
  EXPECT_EQ(empty.alignment.yaw_rad, 0.0);
  // One pose: translation only, exact fit.
  const std::vector<Pose2> t1 = {{1, 2, 0.3}}, e1 = {{4, 6, -1.0}};
  const AteResult one = ate2D(t1, e1);
  EXPECT_EQ(one.rmse_m, 0.0);
  EXPECT_EQ(one.alignment.yaw_rad, 0.0);
  EXPECT_DOUBLE_EQ(one.alignment.tx_m, -3.0);
  EXPECT_DOUBLE_EQ(one.alignment.ty_m, -4.0);
  // Estimate stuck at one point (odometry never moved): identity rotation, centroids matched,
  // ATE = RMS spread of the truth about its centroid (2, 0): √((4 + 0 + 4)/3).
  const std::vector<Pose2> t3 = {{0, 0, 0}, {2, 0, 0}, {4, 0, 0}};
  const std::vector<Pose2> e3 = {{5, 5, 0}, {5, 5, 0}, {5, 5, 0}};
  const AteResult stuck = ate2D(t3, e3);
  EXPECT_EQ(stuck.alignment.yaw_rad, 0.0);
  EXPECT_DOUBLE_EQ(stuck.alignment.tx_m, -3.0);
  EXPECT_DOUBLE_EQ(stuck.alignment.ty_m, -5.0);
  EXPECT_NEAR(stuck.rmse_m, std::sqrt(8.0 / 3.0), 1e-12);
  // Both stuck: zero.
  const std::vector<Pose2> t0 = {{1, 1, 0}, {1, 1, 0}};
  const std::vector<Pose2> e0 = {{2, 2, 0}, {2, 2, 0}};
  EXPECT_EQ(ateRmse2D(t0, e0), 0.0);
  // Mismatched lengths are a caller's bug.
  EXPECT_THROW(ate2D(t3, e1), std::invalid_argument);
}

}  // namespace
}  // namespace ab
