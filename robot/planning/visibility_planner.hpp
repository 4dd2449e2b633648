// "visibility": the exact visibility-graph planner as a Planner component, a non-OMPL baseline
// through the same interface. It returns the shortest path itself (path ratio 1); one Dijkstra
// search counts as one iteration, and it makes no sampled collision checks.
#pragma once

#include "robot/api/planner.hpp"
#include "robot/planning/visibility_graph.hpp"

namespace ab {

class VisibilityPlanner final : public Planner {
 public:
  explicit VisibilityPlanner(const PlannerContext& context) : graph_(context.cspace) {}
  PlanAttempt plan(const PlanQuery& query) override;

 private:
  VisibilityGraph graph_;
};

}  // namespace ab
