// One plan: a planner (a registered component: OMPL's by allocator, the exact visibility-graph
// planner, a user's) from a start point to a goal point on the configuration space, with its
// budget in iterations and collision checks, the path smoother (a registered component too),
// the planner's tree or roadmap for pictures and the exact shortest path for scoring.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "robot/api/path_smoother.hpp"
#include "robot/api/planner.hpp"
#include "robot/planning/planner_params.hpp"
#include "robot/planning/visibility_graph.hpp"

namespace ab {

struct PlanRequest {
  Eigen::Vector2d start_m{0.0, 0.0};
  Eigen::Vector2d goal_m{0.0, 0.0};
  std::uint64_t seed = 0;  // every random number of the plan derives from it (derivePlanSeeds)
  // Collect the tree/roadmap edges. OMPL 1.5.2's BITstar::getPlannerData inserts into a
  // function-local static set, so for bitstar/abitstar request it from one thread at a time.
  bool collect_graph = false;
  // Compute PlanResult::optimal. The robot's own planning leaves it off: the episode scores
  // its plans against the exact reference itself.
  bool exact_reference = true;
};

struct PlanResult {
  bool solved = false;  // an exact solution (ends at the goal), not an approximate one
  std::string status;   // OMPL's PlannerStatus text, e.g. "Exact solution"
  int status_code = 0;  // ompl::base::PlannerStatus::StatusType (for the OMPL log)
  std::vector<Eigen::Vector2d> raw_path_m;       // as the planner returned it
  std::vector<Eigen::Vector2d> smoothed_path_m;  // after the smoother (raw when unsolved)
  std::uint64_t iterations = 0;        // planner loop iterations (termination-condition checks)
  std::uint64_t collision_checks = 0;  // planner's state + motion checks
  std::uint64_t smoothing_checks = 0;  // the smoother's checks
  std::vector<std::array<Eigen::Vector2d, 2>> graph_edges_m;  // only with collect_graph
  ShortestPath optimal;  // the exact reference between the same points (exact_reference)
};

// Plans with `planner` on `space.cspace()` (the space both were made for), then smooths a solved
// path with `smoother` (the plan's simplifier seed, derivePlanSeeds); the visibility graph gives
// `optimal`. An OMPL planner reports a start or goal that is not a valid point as unsolved with
// OMPL's "Invalid start"/"Invalid goal". What the smoother throws is a std::runtime_error
// "path smoother '<params.smoother>': <what>".
PlanResult planPath(const VisibilityGraph& space, Planner& planner, PathSmoother& smoother,
                    const PlannerParams& params, const PlanRequest& request);

// The same with the built-in planner params.name and the built-in smoother params.smoother,
// made for this one plan. Throws ab::InputError for an unknown or refused name.
PlanResult planPath(const VisibilityGraph& space, const PlannerParams& params,
                    const PlanRequest& request);

// The built-in planner params.name on `cspace`; InputError as above.
std::unique_ptr<Planner> makeBuiltinPlanner(const BinaryGrid& cspace, const PlannerParams& params);
// The built-in smoother params.smoother on `cspace`; InputError for an unknown name.
std::unique_ptr<PathSmoother> makeBuiltinSmoother(const BinaryGrid& cspace,
                                                  const PlannerParams& params);

}  // namespace ab
