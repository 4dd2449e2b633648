// The planner-only mission; see plan_queries.hpp.
#include "robot/stack/plan_queries.hpp"

#include <stdexcept>

#include "robot/stack/goal_sampler.hpp"

namespace ab {

PlanQueriesResult runPlanQueries(const RobotKnowledge& knowledge, const StackSettings& settings,
                                 const Eigen::Vector2d& start_m, std::uint64_t planner_seed,
                                 std::uint64_t goal_seed, bool keep_plans,
                                 const Components& components) {
  BasePlanner planner(knowledge, settings, planner_seed, keep_plans, components);
  const std::optional<Eigen::Vector2d> start =
      planner.nearestValid(start_m, BasePlanner::max_start_shift_m);
  if (!start) throw std::runtime_error("plan queries: the start pose is not in the free space");
  const QueryParams& q = knowledge.mission.queries;
  PlanQueriesResult out;
  out.goals_m = sampleGoalChain(planner.cspace(), *start, q.count, q.min_distance_m, goal_seed);
  Eigen::Vector2d from = *start;
  for (const Eigen::Vector2d& goal : out.goals_m) {
    // No simulated time passes: t_s is 0 for every plan.
    (void)planner.plan(from, goal, 0.0, "query");
    from = goal;
  }
  out.plans = planner.plans();
  return out;
}

}  // namespace ab
