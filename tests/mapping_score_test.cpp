// Map scores (sim/score/map_score) on hand-made grids with hand-counted answers.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/score/map_score.hpp"

namespace ab {
namespace {

BinaryGrid row(std::vector<std::uint8_t> cells) {
  BinaryGrid g;
  g.geometry.width = static_cast<int>(cells.size());
  g.geometry.height = 1;
  g.occupied = std::move(cells);
  return g;
}

TEST(MappingScore, CountsAgreementCoverageAndBothErrorRates) {
  // Cells:       0  1  2  3  4  5  6  7  8  9
  const BinaryGrid truth = row({0, 0, 0, 0, 0, 0, 1, 1, 1, 1});
  const BinaryGrid built = row({0, 0, 1, 0, 0, 0, 1, 0, 1, 0});
  const std::vector<std::uint8_t> seen{1, 1, 1, 1, 0, 0, 1, 1, 0, 0};
  const MapScores s = scoreMap(truth, built, seen);
  EXPECT_EQ(s.observed_cells, 6u);
  EXPECT_DOUBLE_EQ(s.accuracy, 4.0 / 6.0);              // cells 2 and 7 disagree
  EXPECT_DOUBLE_EQ(s.coverage, 4.0 / 6.0);              // free 0..5 of which 0..3 seen
  EXPECT_DOUBLE_EQ(s.false_obstacle_rate, 1.0 / 4.0);   // cell 2 of seen free 0..3
  EXPECT_DOUBLE_EQ(s.missed_obstacle_rate, 1.0 / 2.0);  // cell 7 of seen obstacles 6, 7
}

TEST(MappingScore, FreeRegionLimitsTheSpaceToCover) {
  const BinaryGrid truth = row({0, 0, 1, 0, 0});
  const std::vector<std::uint8_t> seen{1, 0, 1, 0, 0};
  const std::vector<std::uint8_t> region{1, 1, 0, 0, 0};  // cells 3, 4 lie outside the walls
  EXPECT_DOUBLE_EQ(scoreMap(truth, truth, seen, region).coverage, 0.5);
  EXPECT_DOUBLE_EQ(scoreMap(truth, truth, seen).coverage, 0.25);
  EXPECT_DOUBLE_EQ(scoreMap(truth, truth, seen).accuracy, 1.0);
}

TEST(MappingScore, NothingObservedIsNaNAndMismatchedSizesThrow) {
  const BinaryGrid truth = row({0, 1});
  const MapScores s = scoreMap(truth, truth, std::vector<std::uint8_t>{0, 0});
  EXPECT_TRUE(std::isnan(s.accuracy));
  EXPECT_TRUE(std::isnan(s.false_obstacle_rate));
  EXPECT_DOUBLE_EQ(s.coverage, 0.0);
  EXPECT_THROW(scoreMap(truth, row({0}), std::vector<std::uint8_t>{0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace ab
