// Frontier extraction, clustering, grid shortest paths and goal selection on hand-made maps.
#include <gtest/gtest.h>

#include <cmath>

#include "robot/mapping/explorer.hpp"
#include "robot/mapping/frontiers.hpp"
#include "robot/mapping/grid_search.hpp"

namespace ab {
namespace {

CellMap filled(int w, int h, Cell c, double res = 0.1) {
  CellMap m;
  m.geometry.width = w;
  m.geometry.height = h;
  m.geometry.resolution_m = res;
  m.cells.assign(m.geometry.cells(), c);
  return m;
}

void set(CellMap& m, int x0, int y0, int x1, int y1, Cell c) {  // inclusive rectangle
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) m.cells[m.geometry.index(x, y)] = c;
}

TEST(MappingFrontier, FreeCellsNextToUnknownFormOneCluster) {
  CellMap m = filled(10, 10, Cell::Unknown);
  set(m, 0, 0, 4, 9, Cell::Free);  // left half known free
  const auto mask = frontierMask(m);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) EXPECT_EQ(mask[m.geometry.index(x, y)], x == 4 ? 1 : 0);
  const auto clusters = frontierClusters(m, 1);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].cells.size(), 10u);
  EXPECT_NEAR(clusters[0].centroid_m.x(), 0.45, 1e-12);
  EXPECT_NEAR(clusters[0].centroid_m.y(), 0.50, 1e-12);
}

TEST(MappingFrontier, ObstaclesSplitClustersAndSmallOnesAreDropped) {
  CellMap m = filled(12, 12, Cell::Unknown);
  set(m, 0, 0, 5, 11, Cell::Free);
  set(m, 5, 6, 5, 6, Cell::Occupied);   // splits the column x = 5 into y 0..5 and 7..11
  set(m, 5, 9, 5, 11, Cell::Occupied);  // the upper part keeps y 7..8 only
  const auto clusters = frontierClusters(m, 3);
  ASSERT_EQ(clusters.size(), 1u);  // the 2-cell one is dropped
  EXPECT_EQ(clusters[0].cells.size(), 6u);
  EXPECT_EQ(frontierClusters(m, 1).size(), 2u);
  // Diagonal frontier cells join (8-connected).
  CellMap d = filled(6, 6, Cell::Occupied);
  set(d, 1, 1, 1, 1, Cell::Free);
  set(d, 2, 2, 2, 2, Cell::Free);
  set(d, 2, 1, 2, 1, Cell::Unknown);
  EXPECT_EQ(frontierClusters(d, 1).size(), 1u);
}

TEST(MappingFrontier, DijkstraMeasuresPathsAroundAWallWithoutCuttingCorners) {
  BinaryGrid g;
  g.geometry.width = 7;
  g.geometry.height = 5;
  g.geometry.resolution_m = 1.0;
  g.occupied.assign(35, 0);
  for (int y = 0; y <= 3; ++y) g.occupied[g.geometry.index(3, y)] = 1;  // wall x = 3, gap at y = 4
  const PathField f = gridDijkstra(g, 0, 0);
  // To the gap (3,4): octile distance to (2,4) is 2√2 + 2, then 1 (the diagonal (2,3)->(3,4)
  // would cut the wall's corner (3,3)). On to (6,0): (3,4)->(4,4) 1 (again no corner cut), then
  // octile from (4,4): 2√2 + 2.
  EXPECT_NEAR(f.distance_m[g.geometry.index(3, 4)], 2 * std::sqrt(2.0) + 3.0, 1e-12);
  EXPECT_NEAR(f.distance_m[g.geometry.index(6, 0)], 4 * std::sqrt(2.0) + 6.0, 1e-12);
  EXPECT_FALSE(f.reachable(g.geometry.index(3, 0)));
  const auto path = extractPath(f, g.geometry.index(6, 0));
  ASSERT_FALSE(path.empty());
  EXPECT_DOUBLE_EQ(path.front().x(), 0.5);
  EXPECT_DOUBLE_EQ(path.back().x(), 6.5);
  for (const auto& p : path) EXPECT_FALSE(g.blocked(int(p.x()), int(p.y())));
}

// Two rooms of unknown beyond a corridor: a small one near the robot, a big one far away.
CellMap twoRooms() {
  CellMap m = filled(60, 20, Cell::Occupied);
  set(m, 1, 8, 58, 11, Cell::Free);       // corridor y 8..11
  set(m, 10, 12, 14, 14, Cell::Unknown);  // small room near x = 12
  set(m, 35, 12, 55, 18, Cell::Unknown);  // big room near x = 45
  return m;
}

TEST(MappingFrontier, NearestTakesTheCloseRoomInformationGainTheBigOne) {
  ExplorationParams p;
  p.inflation_radius_m = 0.1;
  p.min_frontier_cells = 3;
  p.gain_radius_m = 1.0;
  p.min_goal_distance_m = 0.2;
  const Pose2 robot{0.35, 0.95, 0.0};  // cell (3, 9)
  const ExplorationGoal near = Explorer(p, FrontierGoal::Nearest, 1).next(twoRooms(), robot);
  ASSERT_FALSE(near.done);
  EXPECT_EQ(near.frontiers, 2);
  EXPECT_NEAR(near.goal_m.x(), 1.25, 0.11);  // centre of the small room's frontier x 10..14
  // Row 10: the frontier row 11 borders unknown and walls, so it lies within the radius.
  EXPECT_NEAR(near.goal_m.y(), 1.05, 1e-9);
  const ExplorationGoal gain =
      Explorer(p, FrontierGoal::InformationGain, 1).next(twoRooms(), robot);
  ASSERT_FALSE(gain.done);
  EXPECT_GT(gain.goal_m.x(), 3.5);
  EXPECT_GT(gain.path_m, near.path_m);
  ASSERT_FALSE(gain.path.empty());
  EXPECT_NEAR((gain.path.back() - gain.goal_m).norm(), 0.0, 1e-12);
}

TEST(MappingFrontier, DoneWhenNoFrontierIsReachable) {
  ExplorationParams p;
  p.inflation_radius_m = 0.1;
  p.min_frontier_cells = 1;
  CellMap m = filled(20, 20, Cell::Occupied);
  set(m, 1, 1, 8, 8, Cell::Free);
  EXPECT_TRUE(Explorer(p, FrontierGoal::Nearest, 1).next(m, {0.45, 0.45, 0.0}).done);
  set(m, 12, 12, 14, 14, Cell::Free);  // a frontier behind walls
  set(m, 13, 15, 13, 15, Cell::Unknown);
  const ExplorationGoal g = Explorer(p, FrontierGoal::Nearest, 1).next(m, {0.45, 0.45, 0.0});
  EXPECT_EQ(g.frontiers, 1);
  EXPECT_TRUE(g.done);
}

TEST(MappingFrontier, WanderGoalsAreReachableAndSeeded) {
  ExplorationParams p;
  p.inflation_radius_m = 0.1;
  p.min_frontier_cells = 3;
  Explorer a(p, FrontierGoal::Wander, 7), b(p, FrontierGoal::Wander, 7),
      c(p, FrontierGoal::Wander, 8);
  bool differs = false;
  for (int k = 0; k < 5; ++k) {
    const CellMap m = twoRooms();
    const ExplorationGoal ga = a.next(m, {0.35, 0.95, 0.0});
    const ExplorationGoal gb = b.next(m, {0.35, 0.95, 0.0});
    const ExplorationGoal gc = c.next(m, {0.35, 0.95, 0.0});
    ASSERT_FALSE(ga.done);
    EXPECT_EQ(ga.goal_m, gb.goal_m);
    differs |= ga.goal_m != gc.goal_m;
    EXPECT_GE(ga.goal_m.y(), 0.95 - 1e-9);  // rows 9, 10: rows 8 and 11 border walls
    EXPECT_LE(ga.goal_m.y(), 1.05 + 1e-9);
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace ab
