// The exploration strategy, a component a user may replace (exploration.strategy,
// exploration.params): from the map the robot has built so far and its believed pose to the next
// exploration goal. The autonomous mission asks for a goal each time it decides to explore, plans
// to it and drives there; it ends exploring itself on coverage or time (exploration.coverage_goal,
// exploration.budget_s), or when the strategy says done. The built-ins: "nearest_frontier",
// "information_gain" and "rrt_wander" (robot/mapping/explorer.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/api/component_params.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/geom/cell_map.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

struct ExplorationGoal {
  bool done = false;                 // nothing left to explore from here
  Eigen::Vector2d goal_m{0.0, 0.0};  // world frame; the mission plans to the nearest valid point
  // What a strategy may add about its choice (the built-ins fill it; the mission plans its own
  // path): a cell path from the robot to the goal, that path pulled taut and its length.
  std::vector<Eigen::Vector2d> path;
  std::vector<Eigen::Vector2d> waypoints;
  double path_m = 0.0;
  // Frontier clusters seen: done with some left makes the mission go back to an earlier goal
  // and ask again from there.
  int frontiers = 0;
};

class ExplorationStrategy {
 public:
  virtual ~ExplorationStrategy() = default;
  // `map`: the built lidar map, world frame, with the shelf fronts the camera has not yet seen
  // marked unknown; `pose`: the believed pose. A goal offered again means the last one did not
  // clear what it was chosen for.
  virtual ExplorationGoal next(const CellMap& map, const Pose2& pose) = 0;
};

// What a strategy is made from, once per episode: all the robot may know, its own parameters
// (exploration.params; a built-in strategy finds the exploration section among them as
// settings) and the seed of its random stream.
struct ExplorationContext {
  const RobotKnowledge& knowledge;
  const ComponentParams& params;
  std::uint64_t seed = 0;
};

}  // namespace ab
