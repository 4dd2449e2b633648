// The autonomous mission's ledger of mapped blocks: sightings threshold, attempts, and second
// estimates of a block already dealt with.
#include <gtest/gtest.h>

#include "robot/stack/block_targets.hpp"

namespace ab {
namespace {

BlockMap mapWith(std::initializer_list<std::pair<Eigen::Vector3d, int>> entries) {
  BlockMap m(0.05);
  for (const auto& [p, n] : entries)
    for (int k = 0; k < n; ++k) m.add({p, 1.0});
  return m;
}

TEST(BlockTargets, SightingsAttemptsAndDuplicates) {
  AutonomyParams p;
  p.min_sightings = 2;
  p.attempts_per_block = 2;
  const BlockMap m = mapWith({{{1.0, 0.0, 0.575}, 3},
                              {{2.0, 0.0, 0.575}, 1},
                              {{1.0, 0.0, 1.075}, 2},
                              {{1.1, 0.0, 0.575}, 2}});
  BlockTargets t(p);
  // Entry 1 has one sighting only.
  EXPECT_EQ(t.candidates(m), (std::vector<int>{0, 2, 3}));
  t.markFailed(0, m);
  EXPECT_EQ(t.status(0), TargetStatus::Open);
  EXPECT_EQ(t.attempts(0), 1);
  t.markFailed(0, m);
  EXPECT_EQ(t.status(0), TargetStatus::GivenUp);
  // Entry 3 lies 0.1 m from the given-up entry 0 (a second estimate of it); entry 2 is the
  // other board, 0.5 m above.
  EXPECT_EQ(t.candidates(m), (std::vector<int>{2}));
  t.markCollected(2, m);
  EXPECT_EQ(t.collected(), 1);
  EXPECT_TRUE(t.candidates(m).empty());
}

}  // namespace
}  // namespace ab
