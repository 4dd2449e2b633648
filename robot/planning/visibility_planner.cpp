// The exact planner; see visibility_planner.hpp.
#include "robot/planning/visibility_planner.hpp"

#include <ompl/base/PlannerStatus.h>

namespace ab {

PlanAttempt VisibilityPlanner::plan(const PlanQuery& query) {
  ShortestPath exact = graph_.shortestPath(query.start_m, query.goal_m);
  PlanAttempt a;
  a.solved = exact.found;
  const ompl::base::PlannerStatus status(exact.found
                                             ? ompl::base::PlannerStatus::EXACT_SOLUTION
                                             : ompl::base::PlannerStatus::ABORT);
  a.status = exact.found ? status.asString() : "No path";
  a.status_code = static_cast<int>(ompl::base::PlannerStatus::StatusType(status));
  a.iterations = 1;
  if (exact.found) a.path_m = std::move(exact.points_m);
  if (query.collect_graph)
    for (std::size_t i = 1; i < a.path_m.size(); ++i) a.graph_edges_m.push_back({a.path_m[i - 1], a.path_m[i]});
  return a;
}

}  // namespace ab
