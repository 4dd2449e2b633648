// The base's path planner, a component a user may replace (planner.name, planner.params): from
// a start to a goal on the configuration space the built-in stack hands it (the store plan
// rasterised and inflated by the footprint radius + planner.margin_m; 1 = blocked), within the
// work budget of planner.max_iterations and planner.max_collision_checks. The stack smooths the
// path (planner.smoother) and scores it against the exact shortest path, whatever the planner.
// The built-ins: every deterministic OMPL planner of `aislebench list planners`, each made by its
// allocator, and "visibility", the exact visibility-graph planner.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "robot/api/component_params.hpp"
#include "robot/geom/grid_map.hpp"

namespace ab {

struct PlanQuery {
  Eigen::Vector2d start_m{0.0, 0.0};  // world frame; both are valid points of the space
  Eigen::Vector2d goal_m{0.0, 0.0};
  std::uint64_t seed = 0;      // every random number of the plan derives from this
  bool collect_graph = false;  // fill PlanAttempt::graph_edges_m (for pictures)
};

struct PlanAttempt {
  bool solved = false;                  // an exact solution: path_m ends at the goal
  std::string status;                   // e.g. "Exact solution", "Timeout"
  int status_code = 0;                  // as OMPL's PlannerStatus::StatusType (its benchmark log)
  std::vector<Eigen::Vector2d> path_m;  // start ... goal when solved
  std::uint64_t iterations = 0;         // its work, in the budget's units
  std::uint64_t collision_checks = 0;
  std::vector<std::array<Eigen::Vector2d, 2>> graph_edges_m;  // its tree or roadmap, if asked
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlanAttempt plan(const PlanQuery& query) = 0;
};

// A plan's work budget (planner.max_iterations, planner.max_collision_checks): a plan stops
// at whichever is reached first. Budgets count work, never seconds.
struct PlanBudget {
  int max_iterations = 20000;          // planner loop iterations (termination-condition checks)
  int max_collision_checks = 2000000;  // state + motion checks
};

// What a planner is made from, once per episode: the space it plans in (it outlives the
// planner), its own parameters (planner.params) and the work budget of each plan. The built-in
// stack adds the rest of its planner section to the parameters as settings
// (robot/planning/planner_params.hpp), which the built-in planners read.
struct PlannerContext {
  const BinaryGrid& cspace;
  const ComponentParams& params;
  PlanBudget budget;
};

}  // namespace ab
