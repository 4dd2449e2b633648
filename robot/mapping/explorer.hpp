// The built-in exploration strategies (exploration.strategy; robot/stack/builtin_components.cpp
// registers them): the nearest frontier by path distance, the frontier with the best information
// gain per metre, or the reference project's goalless RRT wander (random goals in reachable free
// space). Stopping on coverage or time is the episode's business
// (it alone knows the true free space and the clock); the explorer says done when no frontier it
// can reach is left.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/api/exploration_strategy.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/mapping/cell_map.hpp"
#include "robot/mapping/grid_search.hpp"
#include "robot/mapping/mapping_params.hpp"
#include "robot/rng/rng.hpp"

namespace ab {

// The built-ins' goal rules (each registered as an exploration strategy of its own).
enum class FrontierGoal {
  Nearest,          // nearest_frontier: least path distance
  InformationGain,  // information_gain: most unknown cells per metre
  Wander,           // rrt_wander: the reference project's random goals
};

class Explorer final : public ExplorationStrategy {
 public:
  // `seed` drives the wander baseline's random goals.
  Explorer(const ExplorationParams& params, FrontierGoal rule, std::uint64_t seed);

  // The next goal from the map and the believed pose. Reachable space: known free cells farther
  // than inflation_radius_m from every occupied or unknown cell (the robot drives only where it
  // has seen that it fits), searched by Dijkstra from the robot's cell (or the nearest such cell
  // within three radii: the lidar's blind sector behind the robot is unknown). A frontier
  // cluster's goal is the reachable cell nearest to its centroid among those within the radius
  // plus two cells of one of its cells; goals within min_goal_distance_m of the robot or of an
  // earlier goal are skipped (call next() once per goal: an earlier goal that is offered again
  // did not clear its frontier). Nearest: least path distance. Information gain: most unknown
  // cells within gain_radius_m per (1 m + path distance). Wander: the reachable cell nearest to
  // a uniform random point of the grid, while any frontier is reachable.
  ExplorationGoal next(const CellMap& map, const Pose2& pose) override;

 private:
  ExplorationParams params_;
  FrontierGoal rule_;
  Rng rng_;
  std::vector<Eigen::Vector2d> earlier_goals_;
  // Buffers reused from call to call (they hold no state between calls).
  GridDijkstra search_;
  PathField field_;
  std::vector<std::uint8_t> candidate_;  // cells judged for the current cluster
  std::vector<std::size_t> judged_;      // their indices, to clear candidate_
  std::vector<std::uint8_t> reached_;    // the cells reachable from the robot's
  std::vector<std::int64_t> chosen_;     // each cluster's goal cell, in cluster order
  std::vector<std::uint8_t> target_;     // chosen_ as a mask (all zero between calls)
};

}  // namespace ab
