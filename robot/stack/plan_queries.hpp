// The planner-only mission (mission.strategy: plan_queries): a seeded chain of goals on the
// store plan's configuration space, each planned from the goal before with the scenario's
// planner and smoother and reported (the episode scores them against the exact shortest path).
// The base does not drive.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/api/robot_knowledge.hpp"
#include "robot/api/robot_report.hpp"
#include "robot/stack/base_planner.hpp"

namespace ab {

struct PlanQueriesResult {
  std::vector<Eigen::Vector2d> goals_m;  // world frame, in query order
  std::vector<PlanReport> plans;         // one per query
};

// mission.queries.count queries from `start_m` (the robot's start, moved onto the free space as
// BasePlanner moves a start): goals from `goal_seed` (sampleGoalChain), plans from
// `planner_seed` (BasePlanner, with the planner `components` names; `keep_plans` keeps their
// trees). A failed query does not change the next one's start: the chain of goals is the same
// whatever the planner finds.
PlanQueriesResult runPlanQueries(const RobotKnowledge& knowledge, const StackSettings& settings,
                                 const Eigen::Vector2d& start_m, std::uint64_t planner_seed,
                                 std::uint64_t goal_seed, bool keep_plans,
                                 const Components& components);

}  // namespace ab
