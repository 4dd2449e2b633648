// Cell-counting map scores; see map_score.hpp.
#include "sim/score/map_score.hpp"

#include <limits>
#include <stdexcept>

namespace ab {
namespace {

double ratio(std::size_t num, std::size_t den) {
  return den == 0 ? std::numeric_limits<double>::quiet_NaN()
                  : static_cast<double>(num) / static_cast<double>(den);
}

}  // namespace

MapScores scoreMap(const BinaryGrid& truth, const BinaryGrid& estimate,
                   std::span<const std::uint8_t> observed,
                   std::span<const std::uint8_t> free_region) {
  const std::size_t n = truth.occupied.size();
  if (estimate.occupied.size() != n || observed.size() != n ||
      (!free_region.empty() && free_region.size() != n))
    throw std::invalid_argument("scoreMap: grids and masks must have the same number of cells");
  std::size_t seen = 0, agree = 0, seen_free = 0, false_obst = 0, seen_obst = 0, missed = 0;
  std::size_t to_cover = 0, covered = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool t = truth.occupied[i] != 0, e = estimate.occupied[i] != 0, o = observed[i] != 0;
    const bool in_f = !t && (free_region.empty() || free_region[i] != 0);
    to_cover += in_f ? 1 : 0;
    covered += in_f && o ? 1 : 0;
    if (!o) continue;
    ++seen;
    agree += e == t ? 1 : 0;
    seen_free += t ? 0 : 1;
    false_obst += !t && e ? 1 : 0;
    seen_obst += t ? 1 : 0;
    missed += t && !e ? 1 : 0;
  }
  MapScores s;
  s.accuracy = ratio(agree, seen);
  s.coverage = ratio(covered, to_cover);
  s.false_obstacle_rate = ratio(false_obst, seen_free);
  s.missed_obstacle_rate = ratio(missed, seen_obst);
  s.observed_cells = seen;
  return s;
}

}  // namespace ab
