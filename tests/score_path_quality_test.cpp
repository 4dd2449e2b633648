// Path quality on hand-computed cases: length, ratio and its below-optimum flag, angle over
// length, cusps, clearance to obstacle cells, and the per-episode aggregate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/score/path_quality.hpp"

namespace ab {
namespace {

using Eigen::Vector2d;

BinaryGrid grid10() {
  BinaryGrid g;
  g.geometry = {0.0, 0.0, 1.0, 10, 10};
  g.occupied.assign(100, 0);
  g.occupied[g.geometry.index(5, 5)] = 1;
  return g;
}

TEST(ScorePathQuality, LengthTurnsAndCusps) {
  // An L (a 90° turn) then a reversal (180°): length 3 + 4 + 2, turn π/2 + π; both turns
  // exceed 60°, so two cusps.
  const std::vector<Vector2d> path = {{1, 1}, {4, 1}, {4, 5}, {4, 3}};
  const PathQuality q = pathQuality(path, 7.0, grid10(), 0.1);
  EXPECT_DOUBLE_EQ(q.length_m, 9.0);
  EXPECT_DOUBLE_EQ(q.ratio, 9.0 / 7.0);
  EXPECT_FALSE(q.below_optimal);
  EXPECT_NEAR(q.aol_rad_per_m, 1.5 * std::numbers::pi / 9.0, 1e-12);
  EXPECT_EQ(q.cusps, 2);
  EXPECT_EQ(q.segments, 3);
}

TEST(ScorePathQuality, GentleTurnIsNoCusp) {
  const std::vector<Vector2d> path = {{1, 1}, {3, 1}, {5, 2}};  // atan(1/2) ≈ 26.6°
  const PathQuality q = pathQuality(path, 4.0, grid10(), 0.1);
  EXPECT_EQ(q.cusps, 0);
  EXPECT_NEAR(q.aol_rad_per_m, std::atan(0.5) / (2.0 + std::sqrt(5.0)), 1e-12);
}

TEST(ScorePathQuality, BelowOptimalIsFlagged) {
  const std::vector<Vector2d> path = {{1, 1}, {2, 1}};
  EXPECT_TRUE(pathQuality(path, 1.01, grid10(), 0.1).below_optimal);
  EXPECT_FALSE(pathQuality(path, 1.0 + 1e-7, grid10(), 0.1).below_optimal);
  EXPECT_TRUE(std::isnan(pathQuality(path, 0.0, grid10(), 0.1).ratio));
}

TEST(ScorePathQuality, Clearance) {
  const BinaryGrid g = grid10();  // obstacle square [5,6]², border at 0 and 10
  EXPECT_DOUBLE_EQ(obstacleDistance(g, {5.5, 3.0}), 2.0);
  EXPECT_DOUBLE_EQ(obstacleDistance(g, {3.0, 3.0}), std::hypot(2.0, 2.0));
  EXPECT_DOUBLE_EQ(obstacleDistance(g, {1.5, 8.0}), 1.5);  // the left border
  EXPECT_DOUBLE_EQ(obstacleDistance(g, {5.5, 5.5}), 0.0);
  // A horizontal pass under the obstacle at y = 4: closest 1.0 right below it.
  const std::vector<Vector2d> path = {{2.0, 4.0}, {9.0, 4.0}};
  const PathQuality q = pathQuality(path, 7.0, g, 0.25);
  EXPECT_DOUBLE_EQ(q.min_clearance_m, 1.0);
  EXPECT_GT(q.mean_clearance_m, 1.0);
  EXPECT_LT(q.mean_clearance_m, 4.0);
}

TEST(ScorePathQuality, EpisodeAggregate) {
  PathQualityAccumulator acc;
  PathQuality a;
  a.length_m = 10.0;
  a.optimal_m = 8.0;
  a.ratio = 1.25;
  a.aol_rad_per_m = 0.2;
  a.cusps = 1;
  a.min_clearance_m = 0.4;
  a.mean_clearance_m = 1.0;
  PathQuality b = a;
  b.ratio = 1.05;
  b.min_clearance_m = 0.3;
  b.aol_rad_per_m = 0.4;
  acc.addSolved(a, 100, 1000);
  acc.addSolved(b, 50, 500);
  acc.addFailure(20000, 9);
  const PathQualitySummary s = acc.summary();
  EXPECT_EQ(s.plans, 3);
  EXPECT_EQ(s.plan_failures, 1);
  EXPECT_DOUBLE_EQ(s.path_length_m, 20.0);
  EXPECT_DOUBLE_EQ(s.path_optimal_m, 16.0);
  EXPECT_DOUBLE_EQ(s.path_ratio, 1.15);
  EXPECT_DOUBLE_EQ(s.path_aol_rad_per_m, 0.3);
  EXPECT_EQ(s.path_cusps, 2);
  EXPECT_DOUBLE_EQ(s.path_min_clearance_m, 0.3);
  EXPECT_EQ(s.planner_iterations, 20150u);
  EXPECT_EQ(s.collision_checks, 1509u);
  EXPECT_TRUE(std::isnan(PathQualityAccumulator().summary().path_ratio));
}

}  // namespace
}  // namespace ab
