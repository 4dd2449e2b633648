// The plan-query goal sampler: goals are valid and reachable, respect the distance from their
// start, cover the free area uniformly, and depend only on the seed.
#include <gtest/gtest.h>

#include <stdexcept>

#include "robot/planning/cspace.hpp"
#include "robot/stack/goal_sampler.hpp"

namespace ab {
namespace {

// 10 m x 6 m at 0.1 m: a closed room (border cells blocked), with a walled pocket in its
// upper-right corner (x > 8 m, y > 4 m) that no path from the lower-left can reach.
BinaryGrid roomWithPocket() {
  BinaryGrid g;
  g.geometry = {0.0, 0.0, 0.1, 100, 60};
  g.occupied.assign(g.geometry.cells(), 0);
  for (int iy = 0; iy < 60; ++iy)
    for (int ix = 0; ix < 100; ++ix) {
      const bool border = ix == 0 || iy == 0 || ix == 99 || iy == 59;
      const bool pocket_wall = (ix == 79 && iy >= 39) || (iy == 39 && ix >= 79);
      if (border || pocket_wall) g.occupied[g.geometry.index(ix, iy)] = 1;
    }
  return g;
}

TEST(GoalSampler, GoalsAreValidReachableAndFarEnoughFromTheirStart) {
  const BinaryGrid g = roomWithPocket();
  const Eigen::Vector2d start(1.05, 1.05);
  const std::vector<Eigen::Vector2d> goals = sampleGoalChain(g, start, 200, 3.0, 7);
  ASSERT_EQ(goals.size(), 200u);
  Eigen::Vector2d from = start;
  for (const Eigen::Vector2d& p : goals) {
    EXPECT_TRUE(pointFreeWorld(g, p)) << p.transpose();
    EXPECT_FALSE(p.x() > 7.9 && p.y() > 3.9) << "goal in the unreachable pocket " << p.transpose();
    EXPECT_GE((p - from).norm(), 3.0);
    from = p;
  }
}

TEST(GoalSampler, SameSeedSameGoalsOtherSeedOtherGoals) {
  const BinaryGrid g = roomWithPocket();
  const Eigen::Vector2d start(1.05, 1.05);
  const auto a = sampleGoalChain(g, start, 20, 3.0, 11);
  const auto b = sampleGoalChain(g, start, 20, 3.0, 11);
  const auto c = sampleGoalChain(g, start, 20, 3.0, 12);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]);  // bit for bit
  int same = 0;
  for (std::size_t k = 0; k < a.size(); ++k) same += a[k] == c[k];
  EXPECT_EQ(same, 0);
}

TEST(GoalSampler, UniformOverTheReachableArea) {
  // Reachable free cells: the 98 x 58 interior minus the pocket with its walls (ix 79..98,
  // iy 39..58: 20 x 20 cells): 5684 - 400 = 5284. The left half (ix 1..49) holds 49 x 58 = 2842
  // of them: 53.8 %.
  const BinaryGrid g = roomWithPocket();
  const auto goals = sampleGoalChain(g, {1.05, 1.05}, 4000, 0.0, 3);
  int left = 0;
  for (const Eigen::Vector2d& p : goals) left += p.x() < 5.0;
  // Binomial standard deviation for n = 4000, p = 0.538: 0.79 %; allow 4 of them. (The goal
  // chain is a Markov chain, but with no distance limit its draws are independent.)
  EXPECT_NEAR(left / 4000.0, 2842.0 / 5284.0, 0.032);
}

TEST(GoalSampler, BlockedStartOrImpossibleDistanceThrows) {
  const BinaryGrid g = roomWithPocket();
  EXPECT_THROW(sampleGoalChain(g, {0.05, 0.05}, 3, 1.0, 1), std::runtime_error);
  // No two points of the 9.8 m x 5.8 m room are 12 m apart.
  EXPECT_THROW(sampleGoalChain(g, {1.05, 1.05}, 3, 12.0, 1), std::runtime_error);
}

}  // namespace
}  // namespace ab
