// One plan from a planner component, smoothed and scored against the exact reference (see
// plan.hpp).
#include "robot/planning/plan.hpp"

#include <stdexcept>

#include "robot/api/input_error.hpp"
#include "robot/planning/builtin_planners.hpp"
#include "robot/planning/builtin_smoothers.hpp"
#include "robot/planning/planner_registry.hpp"
#include "robot/planning/seeded_ompl.hpp"

namespace ab {

PlanResult planPath(const VisibilityGraph& space, Planner& planner, PathSmoother& smoother,
                    const PlannerParams& params, const PlanRequest& request) {
  PlanResult result;
  if (request.exact_reference) result.optimal = space.shortestPath(request.start_m, request.goal_m);
  PlanAttempt a = planner.plan({request.start_m, request.goal_m, request.seed,
                                request.collect_graph});
  result.solved = a.solved;
  result.status = std::move(a.status);
  result.status_code = a.status_code;
  result.iterations = a.iterations;
  result.collision_checks = a.collision_checks;
  if (a.solved) result.raw_path_m = std::move(a.path_m);
  result.graph_edges_m = std::move(a.graph_edges_m);

  if (!a.solved) return result;  // nothing to smooth: both paths stay empty
  SmoothedPath smoothed;
  try {
    smoothed = smoother.smooth(result.raw_path_m, derivePlanSeeds(request.seed).simplifier);
  } catch (const std::exception& e) {
    throw std::runtime_error("path smoother '" + params.smoother + "': " + e.what());
  }
  result.smoothed_path_m = std::move(smoothed.path_m);
  result.smoothing_checks = smoothed.collision_checks;
  return result;
}

std::unique_ptr<Planner> makeBuiltinPlanner(const BinaryGrid& cspace, const PlannerParams& params) {
  const PlannerTable::Entry* entry = builtinPlanners().find(params.name);
  if (!entry) {
    (void)findPlanner(params.name);  // throws, naming the known planners
    std::string message(params.name);  // a planner of the table that is refused
    message += ": ";
    message += findPlanner(params.name).note;
    throw InputError("", 0, "planner.name", message);
  }
  const ComponentParams part = plannerPartParams(params);
  return entry->make({cspace, part, planBudget(params)});
}

std::unique_ptr<PathSmoother> makeBuiltinSmoother(const BinaryGrid& cspace,
                                                  const PlannerParams& params) {
  const SmootherTable& table = builtinSmoothers();
  if (!table.find(params.smoother))
    throw InputError("", 0, "planner.smoother",
                     "unknown path smoother '" + params.smoother + "'; built in: " + table.names());
  const ComponentParams part = partParams(params.smoother_params, params);
  return table.make("path smoother", params.smoother, {cspace, part});
}

PlanResult planPath(const VisibilityGraph& space, const PlannerParams& params,
                    const PlanRequest& request) {
  const std::unique_ptr<Planner> planner = makeBuiltinPlanner(space.cspace(), params);
  const std::unique_ptr<PathSmoother> smoother = makeBuiltinSmoother(space.cspace(), params);
  return planPath(space, *planner, *smoother, params, request);
}

}  // namespace ab
