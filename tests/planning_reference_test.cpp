// The visibility-graph optimum against shortest paths worked out by hand on a wall with a gap
// and a U-trap, and the configuration-space rules it shares with the planners.
#include <gtest/gtest.h>

#include <cmath>

#include "planning_test_maps.hpp"
#include "robot/planning/cspace.hpp"
#include "robot/planning/visibility_graph.hpp"

namespace ab {
namespace {

using Eigen::Vector2d;

TEST(PlanningReference, StraightLineWhenVisible) {
  const VisibilityGraph graph(test::wallWithGap());
  const ShortestPath p = graph.shortestPath({1.5, 1.5}, {8.5, 9.5});
  ASSERT_TRUE(p.found);
  EXPECT_EQ(p.points_m.size(), 2u);
  EXPECT_NEAR(p.length_m, std::hypot(7.0, 8.0), 1e-12);
}

TEST(PlanningReference, WallWithGapUnderTheUpperWall) {
  // Through the gap cell [10,11] x [5,6]: bends under the upper wall at (10,6) and (11,6).
  const VisibilityGraph graph(test::wallWithGap());
  const ShortestPath p = graph.shortestPath({2.5, 9.5}, {17.5, 9.5});
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.length_m, std::hypot(7.5, 3.5) + 1.0 + std::hypot(6.5, 3.5), 1e-9);
  EXPECT_EQ(graph.corners(), 4u);  // the gap's four corners; the border adds none
  ASSERT_EQ(p.points_m.size(), 4u);
  EXPECT_EQ(p.points_m[1], Vector2d(10.0, 6.0));
  EXPECT_EQ(p.points_m[2], Vector2d(11.0, 6.0));
}

TEST(PlanningReference, WallWithGapTouchesOneCorner) {
  // start → (11, 5) passes the gap at y ≈ 5.53 and touches the lower wall's corner; the direct
  // line would cut the wall cell (10, 4) at x = 11 (y ≈ 4.97).
  const VisibilityGraph graph(test::wallWithGap());
  const ShortestPath p = graph.shortestPath({2.5, 9.5}, {17.5, 1.5});
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.length_m, std::hypot(8.5, 4.5) + std::hypot(6.5, 3.5), 1e-9);
  ASSERT_EQ(p.points_m.size(), 3u);
  EXPECT_EQ(p.points_m[1], Vector2d(11.0, 5.0));
}

TEST(PlanningReference, UTrap) {
  // Grid units (0.5 m): from (10, 8) inside the U over an arm's top, (7,14) → (6,14), down its
  // outer side to (6,6), then to (10, 2) below the bar.
  const VisibilityGraph graph(test::uTrap());
  const ShortestPath p = graph.shortestPath({5.0, 4.0}, {5.0, 1.0});
  ASSERT_TRUE(p.found);
  const double expected = 0.5 * (std::hypot(3.0, 6.0) + 1.0 + 8.0 + std::hypot(4.0, 4.0));
  EXPECT_NEAR(p.length_m, expected, 1e-9);
  EXPECT_EQ(p.points_m.size(), 5u);
}

TEST(PlanningReference, NoPathWhenEnclosedOrInvalid) {
  BinaryGrid g = test::emptyGrid(10, 10, 1.0);
  test::fill(g, 3, 3, 6, 3);
  test::fill(g, 3, 6, 6, 6);
  test::fill(g, 3, 3, 3, 6);
  test::fill(g, 6, 3, 6, 6);
  const VisibilityGraph graph(g);
  EXPECT_FALSE(graph.shortestPath({4.5, 4.5}, {8.5, 8.5}).found);  // boxed in
  EXPECT_FALSE(graph.shortestPath({3.5, 3.5}, {8.5, 8.5}).found);  // start in an obstacle
  EXPECT_TRUE(graph.shortestPath({4.5, 4.5}, {5.5, 5.5}).found);
}

TEST(PlanningCSpace, InflationBySquareDistance) {
  BinaryGrid g = test::emptyGrid(11, 11, 1.0);
  g.occupied[g.geometry.index(5, 5)] = 1;
  auto count = [](const BinaryGrid& b) {
    int n = 0;
    for (int y = 2; y < 9; ++y)  // away from the border (outside counts as obstacle)
      for (int x = 2; x < 9; ++x) n += b.blocked(x, y);
    return n;
  };
  // Touching squares are 0 apart, squares with a gap of (1, 0) cells 1 apart, (1, 1) √2 apart.
  // Blocked means strictly closer than the radius: 0 keeps the map, up to 1 adds the 3x3 ring,
  // just over 1 gives 5x5 without its corners.
  EXPECT_EQ(count(inflateGrid(g, 0.0)), 1);
  EXPECT_EQ(count(inflateGrid(g, 0.5)), 9);
  EXPECT_EQ(count(inflateGrid(g, 1.0)), 9);
  EXPECT_EQ(count(inflateGrid(g, 1.001)), 21);
  EXPECT_EQ(count(inflateGrid(g, 1.4)), 21);
  EXPECT_EQ(count(inflateGrid(g, 1.5)), 25);  // √2 < 1.5: the corners too
  // The border: outside is obstacle, so just over 1 the two outermost rings are blocked.
  const BinaryGrid border = inflateGrid(test::emptyGrid(11, 11, 1.0), 1.001);
  EXPECT_TRUE(border.blocked(1, 5));
  EXPECT_FALSE(border.blocked(2, 5));
}

TEST(PlanningCSpace, SegmentRules) {
  // Two cells touching at a corner: passing the shared vertex diagonally is allowed (it lies in
  // the free cells' closures); running along an edge between two blocked cells is not.
  BinaryGrid g = test::emptyGrid(6, 6, 1.0);
  g.occupied[g.geometry.index(2, 2)] = 1;
  g.occupied[g.geometry.index(3, 3)] = 1;
  EXPECT_TRUE(segmentFree(g, {2.5, 3.5}, {3.5, 2.5}));   // through the pinch at (3, 3)
  EXPECT_FALSE(segmentFree(g, {2.5, 2.5}, {3.5, 3.5}));  // through both blocked cells
  EXPECT_TRUE(segmentFree(g, {1.5, 3.0}, {2.9, 3.0}));   // along the top edge of (2, 2)
  test::fill(g, 2, 3, 2, 3);                             // now (2,2) and (2,3) share an edge
  EXPECT_FALSE(segmentFree(g, {2.5, 1.0}, {2.5, 2.9}));  // inside (2, 2)
  EXPECT_TRUE(segmentFree(g, {2.0, 2.2}, {2.0, 2.8}));   // left edge of (2, 2), (1, 2) free
  EXPECT_FALSE(segmentFree(g, {2.2, 3.0}, {2.8, 3.0}));  // the edge between (2,2) and (2,3)
  double t = -1.0;
  EXPECT_FALSE(segmentFree(g, {0.5, 2.5}, {4.5, 2.5}, &t));
  EXPECT_DOUBLE_EQ(t, 0.375);  // enters cell (2, 2) at x = 2
}

}  // namespace
}  // namespace ab
