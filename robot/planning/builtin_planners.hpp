// The built-in planners as registry entries: every deterministic OMPL planner of the planner
// table (planner_registry.hpp), each made by its allocator, and the exact visibility-graph
// planner. The built-in stack's registry (robot/stack/builtin_components.cpp) takes them from
// here, and so does planPath without a planner of its own.
#pragma once

#include "robot/api/components.hpp"

namespace ab {

void addBuiltinPlanners(PlannerTable& table);

// The built-in planners only; made once, never changed.
const PlannerTable& builtinPlanners();

}  // namespace ab
