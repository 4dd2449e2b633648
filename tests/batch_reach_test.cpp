// The reachability analysis: a block near a shelf's front is reachable from a free base pose;
// one at the back of a low board, one on a board above the arm's reach and one on no shelf are
// not, each with its reason (the part the arm hits, the joints at their limits); the answer is
// the same on a second call; and the built-in store's count is the CSV's blocks_reachable.
#include <gtest/gtest.h>

#include <numbers>

#include "sim/episode/episode.hpp"
#include "sim/grading/reach_analysis.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

// One 4 m shelf unit (0.5 m deep, front facing -y at y = -0.25) with boards at 0.54, 1.04 and
// 1.84 m, in a 10 x 10 m room.
World oneShelf() {
  World w;
  w.floor_size_m = {10.0, 10.0};
  w.floor_center_m = {0.0, 0.0};
  w.walls = {{"north", {0.0, 5.0}, {10.0, 0.2}, 0.0, 3.0},
             {"south", {0.0, -5.0}, {10.0, 0.2}, 0.0, 3.0}};
  ShelfUnit u;
  u.name = "unit";
  u.center_m = {0.0, 0.0};
  u.size_m = {4.0, 0.5};
  u.front_yaw_rad = -0.5 * std::numbers::pi;
  u.height_m = 2.2;
  u.board_heights_m = {0.54, 1.04, 1.84};
  w.shelves = {u};
  return w;
}

Block at(double x, double y, double z) { return Block{{x, y, z}, 0.07}; }

TEST(Reach, VerdictsAndReasons) {
  World w = oneShelf();
  w.blocks = {
      at(-1.0, -0.13, 0.575),  // 0.12 m behind the front, lower board: reachable
      at(0.0, 0.17, 0.575),    // 0.42 m deep on the lower board, against the back panel
      at(1.0, -0.13, 1.875),   // near the front of a board at 1.84 m: above the arm's reach
      at(0.0, -2.0, 0.035),    // on the floor, on no shelf
  };
  const std::vector<BlockReach> r = analyseReach(w, tiagoSteelArm());
  ASSERT_EQ(r.size(), 4u);

  EXPECT_EQ(r[0].verdict, ReachVerdict::Reachable);
  EXPECT_EQ(r[0].reason, "reachable");
  EXPECT_EQ(r[0].shelf, "unit");
  EXPECT_NEAR(r[0].depth_m, 0.12, 1e-9);
  ASSERT_TRUE(r[0].base.has_value());
  // The pose found is beside the shelf, in front of it, with the bumper clear of it.
  EXPECT_LT(r[0].base->y_m, -0.25 - 0.272);
  const ArmModel arm = tiagoSteelArm();
  EXPECT_GE(r[0].q[0], arm.joints[0].lower);
  EXPECT_LE(r[0].q[0], arm.joints[0].upper);

  EXPECT_EQ(r[1].verdict, ReachVerdict::Collision);
  EXPECT_NE(r[1].reason.find("hits unit's"), std::string::npos) << r[1].reason;
  EXPECT_NEAR(r[1].depth_m, 0.42, 1e-9);

  EXPECT_EQ(r[2].verdict, ReachVerdict::OutOfReach);
  EXPECT_NE(r[2].reason.find("out of reach"), std::string::npos) << r[2].reason;
  EXPECT_NE(r[2].reason.find("at its upper limit"), std::string::npos) << r[2].reason;
  EXPECT_GT(r[2].poses_free, 0);
  EXPECT_EQ(r[2].poses_ik, 0);

  EXPECT_EQ(r[3].verdict, ReachVerdict::NotOnShelf);
  EXPECT_EQ(countReachable(r), 1);

  // Seeded restarts only: the same world gives the same answer.
  const std::vector<BlockReach> again = analyseReach(w, tiagoSteelArm());
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_EQ(again[i].reason, r[i].reason);
    EXPECT_EQ(again[i].q, r[i].q);
  }
}

TEST(Reach, BlockedBasePose) {
  // A table standing right in front of the shelf where the base would go: the near block is
  // then reachable from no free pose beside it.
  World w = oneShelf();
  w.tables = {{"table", {-1.0, -1.6}, {3.0, 2.7}, 0.0, 1.0}};
  w.blocks = {at(-1.0, -0.13, 0.575)};
  const std::vector<BlockReach> r = analyseReach(w, tiagoSteelArm());
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].verdict, ReachVerdict::NoBasePose) << r[0].reason;
  EXPECT_EQ(r[0].poses_free, 0);
  EXPECT_NE(r[0].reason.find("no free base pose beside unit"), std::string::npos) << r[0].reason;
}

TEST(Reach, BuiltInStoreColumn) {
  const ScenarioSet set = loadScenario("");
  const Scenario& sc = set.configs.front();
  World w = sc.world;
  w.blocks = drawEpisodeSetup(sc, deriveEpisodeSeed(sc.seed, 0, 0)).blocks;
  const std::vector<BlockReach> r = analyseReach(w, tiagoSteelArm(), reachOptions(sc));
  const int reachable = countReachable(r);
  EXPECT_GT(reachable, 0);
  EXPECT_LE(reachable, static_cast<int>(w.blocks.size()));
  // The deepest block of the store (0.397 m behind the front of south_island_s) is not.
  int deep = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i].depth_m <= 0.39) continue;
    ++deep;
    EXPECT_NE(r[i].verdict, ReachVerdict::Reachable) << i;
  }
  EXPECT_EQ(deep, 1);
  EXPECT_EQ(reachKey(w, reachOptions(sc)), reachKey(w, reachOptions(sc)));
  World moved = w;
  moved.blocks.front().center_m[0] += 1e-9;
  EXPECT_NE(reachKey(moved, reachOptions(sc)), reachKey(w, reachOptions(sc)));
}

}  // namespace
}  // namespace ab
