// One plan from a planner component, smoothed and scored against the exact reference (see
// plan.hpp).
#include "robot/planning/plan.hpp"

#include "robot/api/input_error.hpp"
#include "robot/planning/builtin_planners.hpp"
#include "robot/planning/planner_registry.hpp"
#include "robot/planning/seeded_ompl.hpp"
#include "robot/planning/smoothing.hpp"

namespace ab {

PlanResult planPath(const VisibilityGraph& space, Planner& planner, const PlannerParams& params,
                    const PlanRequest& request) {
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

  CheckCounters smoothing;
  result.smoothed_path_m = smoothPath(space.cspace(), result.raw_path_m, params.smoother, params,
                                      derivePlanSeeds(request.seed).simplifier, smoothing);
  result.smoothing_checks = smoothing.total();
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

PlanResult planPath(const VisibilityGraph& space, const PlannerParams& params,
                    const PlanRequest& request) {
  const std::unique_ptr<Planner> planner = makeBuiltinPlanner(space.cspace(), params);
  return planPath(space, *planner, params, request);
}

}  // namespace ab
