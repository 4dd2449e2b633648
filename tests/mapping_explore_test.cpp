// A simulated exploration of a hand-made room: a robot with a perfect pose hops along the
// explorer's grid paths, maps with log-odds from a marching lidar, and must cover the room's
// reachable free space; each strategy, then the map scores of the result.
#include <gtest/gtest.h>

#include "mapping_test_support.hpp"
#include "robot/mapping/explorer.hpp"
#include "robot/mapping/occupancy_grid.hpp"
#include "sim/score/map_score.hpp"

namespace ab {
namespace {

struct Outcome {
  MapScores scores;
  int goals = 0;
  bool done = false;
};

Outcome explore(FrontierGoal kind) {
  const StorePlan world = test::roomWorld();
  const GridGeometry g = floorGeometry(world, 0.05);
  const BinaryGrid truth = rasterizeWorld(world, g);
  const auto region = reachableFree(truth, 1.5, 3.5);
  OccupancyGrid map(g, MappingParams{});
  ExplorationParams p;
  p.inflation_radius_m = 0.3;
  Explorer explorer(p, kind, 11);
  Pose2 pose{1.5, 3.5, 0.0};
  map.integrate(test::marchScan(truth, pose), pose);
  Outcome out;
  for (; out.goals < 60; ++out.goals) {
    const ExplorationGoal goal = explorer.next(map.cellMap(), pose);
    if (goal.done) {
      out.done = true;
      break;
    }
    // Hop along the path, a scan every 5 cells (0.25 m), facing the direction of travel.
    for (std::size_t i = 5; i < goal.path.size() + 5; i += 5) {
      const std::size_t k = std::min(i, goal.path.size() - 1);
      const Eigen::Vector2d d = goal.path[k] - Eigen::Vector2d(pose.x_m, pose.y_m);
      pose = {goal.path[k].x(), goal.path[k].y(),
              d.norm() > 0 ? std::atan2(d.y(), d.x()) : pose.yaw_rad};
      map.integrate(test::marchScan(truth, pose), pose);
    }
    if (kind == FrontierGoal::Wander &&
        scoreMap(truth, map.obstacles(), map.observedMask(), region).coverage >= 0.95)
      break;
  }
  out.scores = scoreMap(truth, map.obstacles(), map.observedMask(), region);
  return out;
}

TEST(MappingExplore, NearestFrontierCoversTheRoom) {
  const Outcome o = explore(FrontierGoal::Nearest);
  EXPECT_TRUE(o.done);
  EXPECT_GE(o.scores.coverage, 0.95);
  EXPECT_GE(o.scores.accuracy, 0.97);  // perfect pose, exact ranges
}

TEST(MappingExplore, InformationGainCoversTheRoom) {
  const Outcome o = explore(FrontierGoal::InformationGain);
  EXPECT_TRUE(o.done);
  EXPECT_GE(o.scores.coverage, 0.95);
}

TEST(MappingExplore, WanderEventuallyCoversTheRoom) {
  const Outcome o = explore(FrontierGoal::Wander);
  EXPECT_GE(o.scores.coverage, 0.95);
}

}  // namespace
}  // namespace ab
