// The robot's path planning software (planner.*): which OMPL planner, its budget, the smoother
// and the configuration-space inflation.
#pragma once

#include <string>

namespace ab {

enum class SmootherKind { None, Shortcut, BSpline, Seed };

struct PlannerParams {
  std::string name = "rrtconnect";  // a name from `aislebench list planners`
  SmootherKind smoother = SmootherKind::Shortcut;
  int max_iterations = 20000;       // budget in planner iterations, never seconds
  double margin_m = 0.05;           // inflation beyond the footprint radius
  double goal_bias = 0.05;          // the seed's RRT goal bias
};

}  // namespace ab
