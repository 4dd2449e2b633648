// The path smoother, a component a user may replace (planner.smoother, planner.smoother_params):
// from the path a planner solved to the path the robot follows, on the configuration space the
// planner planned in. The built-in stack smooths every solved plan once (an unsolved one has no
// path) and reports both paths and the smoother's checks. The built-ins: "none", "shortcut"
// (OMPL's reduceVertices and shortcutPath), "bspline" (OMPL's smoothBSpline) and
// "goal_progress" (the reference project's: a waypoint is kept only when it brings the path
// closer to the goal or the segment skipping it is blocked).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/api/component_params.hpp"
#include "robot/geom/grid_map.hpp"

namespace ab {

struct SmoothedPath {
  std::vector<Eigen::Vector2d> path_m;  // world frame, from the plan's start to its goal
  std::uint64_t collision_checks = 0;   // state + motion checks it made (reported per plan)
};

class PathSmoother {
 public:
  virtual ~PathSmoother() = default;
  // `path_m`: a solved plan, start ... goal, every segment valid in the space. The result must
  // keep the start and the goal and stay valid. Every random number derives from `seed`.
  virtual SmoothedPath smooth(const std::vector<Eigen::Vector2d>& path_m, std::uint64_t seed) = 0;
};

// What a smoother is made from, once per episode: the space the planner plans in (1 = blocked;
// it outlives the smoother) and its own parameters (planner.smoother_params; a built-in smoother
// finds the planner section, planner.smoother_steps and planner.bspline_steps, among them as
// settings).
struct SmootherContext {
  const BinaryGrid& cspace;
  const ComponentParams& params;
};

}  // namespace ab
