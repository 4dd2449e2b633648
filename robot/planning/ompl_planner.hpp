// The OMPL planners as Planner components: one class for all of them, the planner made by its
// allocator in the planner table (seeded_ompl.hpp), on a seeded plane space whose validity and
// motion checkers count their checks against the budget.
#pragma once

#include "robot/api/planner.hpp"
#include "robot/planning/planner_params.hpp"
#include "robot/planning/planner_registry.hpp"

namespace ab {

class OmplPlanner final : public Planner {
 public:
  // Throws InputError for a planner the table refuses (not deterministic).
  OmplPlanner(const PlannerInfo& info, const PlannerContext& context);
  PlanAttempt plan(const PlanQuery& query) override;

 private:
  const PlannerInfo& info_;
  const BinaryGrid& cspace_;
  PlannerParams params_;
};

}  // namespace ab
