// Detection matching and block map scores on hand-made cases.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/score/detection_score.hpp"

namespace ab {
namespace {

TEST(DetectionScore, MatchesWithinTheToleranceOneToOne) {
  const std::vector<BlockView> truth = {
      {0, 20, 10.0, 10.0}, {1, 9, 50.0, 20.0}, {2, 3, 80.0, 30.0}, {3, 30, 100.0, 60.0}};
  const std::vector<ImageDetection> dets = {
      {11.0, 11.0},   // block 0, 1.41 px off: hit
      {10.5, 9.0},    // also near block 0, but it is taken: false positive
      {80.5, 30.0},   // block 2 has 3 pixels: neither hit nor false alarm
      {150.0, 60.0},  // nothing there: false positive
      {50.0, 23.5}};  // 3.5 px from block 1: beyond 3 px, false positive; block 1 missed
  const FrameMatch m = matchDetections(truth, dets);
  EXPECT_EQ(m.tp, 1);
  EXPECT_EQ(m.fp, 3);
  EXPECT_EQ(m.fn, 2);  // blocks 1 and 3 (block 2 is below the visibility threshold)
  ASSERT_EQ(m.hits.size(), 1u);
  // The nearer of the two detections near block 0 wins: (10.5, 9) is 1.118 px away.
  EXPECT_EQ(m.hits[0], std::make_pair(1, 0));
  DetectionTotals t;
  t.add(m);
  t.add(m);
  EXPECT_DOUBLE_EQ(t.precision(), 2.0 / 8.0);
  EXPECT_DOUBLE_EQ(t.recall(), 2.0 / 6.0);
  EXPECT_TRUE(std::isnan(DetectionTotals{}.precision()));
}

TEST(DetectionScore, BlockMapErrorsAndFalseEntries) {
  const std::vector<Eigen::Vector3d> truth = {{0, 0, 0.575}, {1, 0, 0.575}, {5, 5, 1.075}};
  const std::vector<Eigen::Vector3d> mapped = {
      {0.03, 0.04, 0.575}, {1.0, 0.1, 0.575}, {3, 3, 1}, {0.0, 0.2, 0.575}};
  const MapScore s = scoreBlockMap(truth, mapped);
  EXPECT_EQ(s.blocks_mapped, 2);
  EXPECT_EQ(s.false_entries, 2);
  EXPECT_NEAR(s.loc_err_mean_m, (0.05 + 0.1) / 2.0, 1e-12);
}

}  // namespace
}  // namespace ab
