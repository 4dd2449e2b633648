// The camera's coverage of shelf fronts: which strip cells a frame marks (range, field of view,
// open side only) and how unseen strips turn into frontiers of the exploration map.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "robot/mapping/frontiers.hpp"
#include "robot/stack/view_coverage.hpp"

namespace ab {
namespace {

constexpr double kPi = std::numbers::pi;

// A 10 m x 4 m floor at 0.05 m with one 4 m x 0.5 m unit centred at (5, 3), facing -y (front
// face at y = 2.75); its strip is the 0.25 m behind the face: 80 x 5 cells.
struct Scene {
  StorePlan plan;
  GridGeometry g{0.0, 0.0, 0.05, 200, 80};
  CameraParams camera;
  Scene() {
    ShelfUnit u;
    u.center_m = {5.0, 3.0};
    u.size_m = {4.0, 0.5};
    u.front_yaw_rad = -kPi / 2;
    plan.shelves.push_back(u);
  }
};

TEST(ViewCoverage, MarksOnlyTheStripInViewFromItsOpenSide) {
  Scene s;
  ViewCoverage v(s.plan, s.g, s.camera, 2.5);
  EXPECT_DOUBLE_EQ(v.coverage(), 0.0);
  // Behind the shelf (y = 3.6, facing -y): the face's back side, nothing is marked.
  v.observe({5.0, 3.6, -kPi / 2}, 0.0);
  EXPECT_DOUBLE_EQ(v.coverage(), 0.0);
  // Facing away from the shelf: nothing.
  v.observe({5.0, 1.5, -kPi / 2}, 0.0);
  EXPECT_DOUBLE_EQ(v.coverage(), 0.0);
  // Facing it from y = 1.5 (camera 0.235 m ahead at y = 1.735): the strip's five rows of cell
  // centres lie 1.04 .. 1.24 m away in y, each seen within 0.45 * 2 rad = 0.9 rad of the axis,
  // x = 5 ± dy tan 0.9, on average ± 1.14 tan 0.9 = ± 1.44 m of the 4 m strip.
  v.observe({5.0, 1.5, kPi / 2}, 0.0);
  const double part = v.coverage();
  EXPECT_NEAR(part, 2.0 * 1.14 * std::tan(0.9) / 4.0, 0.01);
  // The same camera pose by panning the head from a base facing +x (pan axis 0.128 m ahead
  // of the base, camera 0.107 m ahead of the pan axis) adds nothing; marks are kept.
  v.observe({5.0 - 0.128, 1.5 + 0.128, 0.0}, kPi / 2);
  EXPECT_DOUBLE_EQ(v.coverage(), part);
}

TEST(ViewCoverage, UnseenStripIsAFrontier) {
  Scene s;
  ViewCoverage v(s.plan, s.g, s.camera, 2.5);
  // A lidar map that knows everything: the shelf occupied, the floor free.
  CellMap lidar;
  lidar.geometry = s.g;
  lidar.cells.assign(s.g.cells(), Cell::Free);
  for (int iy = 0; iy < s.g.height; ++iy)
    for (int ix = 0; ix < s.g.width; ++ix) {
      const double x = s.g.centerX(ix), y = s.g.centerY(iy);
      if (x > 3.0 && x < 7.0 && y > 2.75 && y < 3.25)
        lidar.cells[s.g.index(ix, iy)] = Cell::Occupied;
    }
  EXPECT_TRUE(frontierClusters(lidar, 8).empty());
  const auto unseen = frontierClusters(v.explorationMap(lidar), 8);
  ASSERT_EQ(unseen.size(), 1u);
  EXPECT_NEAR(unseen[0].centroid_m.x(), 5.0, 0.05);
  EXPECT_NEAR(unseen[0].centroid_m.y(), 2.725, 0.03);  // the row of floor cells at the face
  // Seen from three places along the aisle: no frontier left.
  for (double x : {3.5, 5.0, 6.5}) v.observe({x, 1.5, kPi / 2}, 0.0);
  EXPECT_DOUBLE_EQ(v.coverage(), 1.0);
  EXPECT_TRUE(frontierClusters(v.explorationMap(lidar), 8).empty());
}

}  // namespace
}  // namespace ab
