// Seeded goal chains on a configuration space; see goal_sampler.hpp.
#include "robot/stack/goal_sampler.hpp"

#include <stdexcept>
#include <string>

#include "robot/mapping/true_map.hpp"
#include "robot/rng/rng.hpp"

namespace ab {

std::vector<Eigen::Vector2d> sampleGoalChain(const BinaryGrid& cspace,
                                             const Eigen::Vector2d& start_m, int count,
                                             double min_distance_m, std::uint64_t seed) {
  const GridGeometry& g = cspace.geometry;
  const std::vector<std::uint8_t> reachable = reachableFree(cspace, start_m.x(), start_m.y());
  std::vector<std::size_t> cells;
  for (std::size_t i = 0; i < reachable.size(); ++i)
    if (reachable[i]) cells.push_back(i);
  if (cells.empty())
    throw std::runtime_error("plan queries: the start lies outside the free space");
  // Cells have equal area, so a uniform cell and a uniform point in its square are uniform over
  // the free area; the closed square of a free cell is valid throughout (cspace.hpp).
  Rng rng(seed);
  std::vector<Eigen::Vector2d> goals;
  Eigen::Vector2d from = start_m;
  for (int k = 0; k < count; ++k) {
    bool found = false;
    for (int draw = 0; draw < kMaxGoalDraws && !found; ++draw) {
      const std::size_t cell = cells[rng.below(cells.size())];
      const int ix = static_cast<int>(cell % static_cast<std::size_t>(g.width));
      const int iy = static_cast<int>(cell / static_cast<std::size_t>(g.width));
      const Eigen::Vector2d p(g.origin_x_m + (ix + rng.uniform01()) * g.resolution_m,
                              g.origin_y_m + (iy + rng.uniform01()) * g.resolution_m);
      if ((p - from).norm() < min_distance_m) continue;
      goals.push_back(p);
      from = p;
      found = true;
    }
    if (!found)
      throw std::runtime_error("plan queries: no goal " + std::to_string(min_distance_m) +
                               " m from query " + std::to_string(k) + "'s start in " +
                               std::to_string(kMaxGoalDraws) +
                               " draws (mission.queries.min_distance_m too large?)");
  }
  return goals;
}

}  // namespace ab
