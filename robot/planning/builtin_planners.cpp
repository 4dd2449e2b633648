// The built-in planners as registry entries; see builtin_planners.hpp.
#include "robot/planning/builtin_planners.hpp"

#include <memory>
#include <string>

#include "robot/planning/ompl_planner.hpp"
#include "robot/planning/planner_registry.hpp"
#include "robot/planning/visibility_planner.hpp"

namespace ab {

void addBuiltinPlanners(PlannerTable& table) {
  for (const PlannerInfo& info : plannerRegistry()) {
    if (!info.deterministic) continue;  // refused; `aislebench list planners` says why
    std::string summary = "OMPL ";
    summary += info.ompl_name;
    summary += info.asymptotically_optimal ? ", asymptotically optimal: " : ": ";
    summary += info.note;
    const PlannerInfo* known = &info;
    table.add({std::string(info.name), summary, {}, [known](const PlannerContext& c) {
                 return std::make_unique<OmplPlanner>(*known, c);
               }});
  }
  table.add({"visibility",
             "the exact shortest path on the visibility graph of the space's corners (not "
             "OMPL; no sampling, path ratio 1)",
             {},
             [](const PlannerContext& c) { return std::make_unique<VisibilityPlanner>(c); }});
}

// Immutable once made (thread-safe initialisation of a constant table).
const PlannerTable& builtinPlanners() {
  static const PlannerTable table = [] {
    PlannerTable t;
    addBuiltinPlanners(t);
    return t;
  }();
  return table;
}

}  // namespace ab
