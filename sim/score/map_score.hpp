// Scores of a built map against the ground-truth map on the same grid: agreement, coverage and
// the two error rates (map_accuracy, map_coverage, false_obstacle_rate, missed_obstacle_rate).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "robot/geom/grid_map.hpp"

namespace ab {

// With T = true occupancy, E = built occupancy (1 = obstacle), O = observed cells,
// F = the true free space to cover (T = 0 and inside `free_region`, or every T = 0 cell when
// free_region is empty):
//   accuracy             = |{c in O : E(c) = T(c)}| / |O|
//   coverage             = |{c in O ∩ F}| / |F|
//   false_obstacle_rate  = |{c in O : E = 1, T = 0}| / |{c in O : T = 0}|
//   missed_obstacle_rate = |{c in O : E = 0, T = 1}| / |{c in O : T = 1}|
// A ratio with an empty denominator is NaN (nothing was measured).
struct MapScores {
  double accuracy = 0.0;
  double coverage = 0.0;
  double false_obstacle_rate = 0.0;
  double missed_obstacle_rate = 0.0;
  std::size_t observed_cells = 0;
};

// Throws std::invalid_argument when the grids or masks differ in size.
MapScores scoreMap(const BinaryGrid& truth, const BinaryGrid& estimate,
                   std::span<const std::uint8_t> observed,
                   std::span<const std::uint8_t> free_region = {});

}  // namespace ab
