// Tests for sim/score/rpe: KITTI-style segment errors on trajectories with known drift.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "sim/score/rpe.hpp"

namespace ab {
namespace {

// Poses every 0.25 m along +x (exact in binary, so segment ends fall on exact distances).
std::vector<Pose2> straightTruth(int n) {
  std::vector<Pose2> p;
  for (int k = 0; k < n; ++k) p.push_back({0.25 * k, 0.0, 0.0});
  return p;
}

// The same distances driven along an arc of curvature kappa (heading drift kappa rad/m).
std::vector<Pose2> arcEstimate(int n, double kappa) {
  std::vector<Pose2> p;
  for (int k = 0; k < n; ++k) {
    const double s = 0.25 * k, th = kappa * s;
    p.push_back({std::sin(th) / kappa, (1.0 - std::cos(th)) / kappa, th});
  }
  return p;
}

TEST(RpeKitti, PerfectEstimateAndSegmentCount) {
  const auto truth = straightTruth(41);  // 0..10 m
  const std::vector<double> lengths = {1.0, 2.0};
  const RpeResult r = rpeKitti2D(truth, truth, lengths, 4);  // starts every 1 m: 0, 1, …, 10
  // 1 m segments start at 0..9 m (10), 2 m segments at 0..8 m (9).
  EXPECT_EQ(r.segments, 19u);
  EXPECT_EQ(r.trans_pct, 0.0);
  EXPECT_EQ(r.rot_deg_per_m, 0.0);
}

TEST(RpeKitti, KnownRotationDrift) {
  // Truth drives straight, the estimate believes it curves at kappa. For a segment of length L
  // (all segments here end exactly at L): truth step (L, 0, 0), estimate step
  // (sin κL/κ, (1 − cos κL)/κ, κL), so E = (sin κL/κ − L, (1 − cos κL)/κ, κL):
  // rotation error κ rad/m for every L, translation |E.t|/L.
  const double kappa = 0.01;
  const auto truth = straightTruth(41);
  const auto est = arcEstimate(41, kappa);
  const std::vector<double> lengths = {2.0};
  const RpeResult r = rpeKitti2D(truth, est, lengths, 4);
  EXPECT_EQ(r.segments, 9u);
  EXPECT_NEAR(r.rot_deg_per_m, kappa * 180.0 / std::numbers::pi, 1e-9);
  const double L = 2.0;
  const double ex = std::sin(kappa * L) / kappa - L, ey = (1.0 - std::cos(kappa * L)) / kappa;
  EXPECT_NEAR(r.trans_pct, 100.0 * std::hypot(ex, ey) / L, 1e-9);
}

TEST(RpeKitti, RigidlyMovedEstimateHasNoRelativeError) {
  // No alignment is needed: relative motions do not see a global rigid offset.
  const auto truth = arcEstimate(41, 0.2);
  const Pose2 g{3.0, -1.0, 2.0};
  std::vector<Pose2> est;
  for (const Pose2& p : truth) est.push_back(g.compose(p));
  const std::vector<double> lengths = {1.0, 3.0};
  const RpeResult r = rpeKitti2D(truth, est, lengths, 1);
  EXPECT_GT(r.segments, 0u);
  EXPECT_NEAR(r.trans_pct, 0.0, 1e-9);
  EXPECT_NEAR(r.rot_deg_per_m, 0.0, 1e-9);
}

TEST(RpeKitti, DividesByNominalLengthAndEndsAtFirstPoseReachingIt) {
  // Truth poses at 0, 0.75, 1.5 m; a 1 m segment from pose 0 ends at pose 2 (1.5 m travelled).
  // The estimate's last pose is 0.3 m further: error 0.3 m over the nominal 1 m = 30 %, not
  // 0.3/1.5 = 20 %. From pose 1 no pose is 1 m further on, so there is one segment.
  const std::vector<Pose2> truth = {{0, 0, 0}, {0.75, 0, 0}, {1.5, 0, 0}};
  const std::vector<Pose2> est = {{0, 0, 0}, {0.75, 0, 0}, {1.8, 0, 0}};
  const std::vector<double> lengths = {1.0};
  const RpeResult r = rpeKitti2D(truth, est, lengths, 1);
  EXPECT_EQ(r.segments, 1u);
  EXPECT_NEAR(r.trans_pct, 30.0, 1e-12);
  EXPECT_EQ(r.rot_deg_per_m, 0.0);
  // A segment that reaches L exactly counts (≥, not >): 0.75 m from pose 0 ends at pose 1.
  const std::vector<double> exact = {0.75};
  EXPECT_EQ(rpeKitti2D(truth, est, exact, 1).segments, 2u);  // poses 0→1 and 1→2
}

TEST(RpeKitti, NoSegmentIsNotMeasured) {
  const auto truth = straightTruth(5);  // 1 m of path
  const std::vector<double> lengths = {8.0};
  const RpeResult r = rpeKitti2D(truth, truth, lengths, 1);
  EXPECT_EQ(r.segments, 0u);
  EXPECT_TRUE(std::isnan(r.trans_pct));
  EXPECT_TRUE(std::isnan(r.rot_deg_per_m));
  EXPECT_EQ(rpeKitti2D({}, {}, lengths, 1).segments, 0u);
  EXPECT_EQ(rpeKitti2D(truth, truth, {}, 1).segments, 0u);
  EXPECT_EQ(rpeKitti2D(truth, truth, std::vector<double>{0.5}, 0).segments, 3u);  // stride 0 → 1
}

TEST(RpeKitti, BadInputThrows) {
  const auto truth = straightTruth(5);
  const auto shorter = straightTruth(4);
  const std::vector<double> lengths = {1.0}, bad = {0.0};
  EXPECT_THROW(rpeKitti2D(truth, shorter, lengths, 1), std::invalid_argument);
  EXPECT_THROW(rpeKitti2D(truth, truth, bad, 1), std::invalid_argument);
}

}  // namespace
}  // namespace ab
