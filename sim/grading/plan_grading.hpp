// Scores the plans a robot program reports (robot/api/robot_report.hpp) against the exact
// shortest path between the same points on the store plan the robot is given, inflated by its
// footprint radius + planner.margin_m (the path_* and planner columns), and turns them into the
// trace's plans (pictures, --ompl-log). The robot side never grades its own plans.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "robot/api/robot_knowledge.hpp"
#include "robot/api/robot_report.hpp"
#include "robot/planning/plan.hpp"
#include "robot/stack/stack_settings.hpp"
#include "sim/grading/ompl_benchmark_log.hpp"
#include "sim/score/path_quality.hpp"

namespace ab {

// One plan the robot made (world frame), kept for pictures.
struct PlanTrace {
  double t_s = 0.0;
  // "explore" (to a frontier goal), "pregrasp" (to a block) or "query" (plan_queries)
  std::string purpose;
  PlanResult plan;  // raw, smoothed and exact paths, and the planner's tree or roadmap
  OmplRun ompl;     // the same plan as a run of OMPL's benchmark log (--ompl-log)
};

struct GradedPlans {
  PathQualitySummary quality;
  std::vector<PlanTrace> traces;  // one per plan, only when asked for
};

// `knowledge`: what the robot was given (its store plan and footprint); `settings`: the built-in
// stack's planner margin and the mapping resolution the space is rastered at.
GradedPlans gradePlans(const RobotKnowledge& knowledge, const StackSettings& settings,
                       std::span<const PlanReport> plans, bool keep_traces);

}  // namespace ab
