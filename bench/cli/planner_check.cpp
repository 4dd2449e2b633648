// The planner.name check; see planner_check.hpp. The planner registry (core/planning) knows
// the names; the scenario loader keeps planner.name as text, so the check is made here.
#include "bench/cli/planner_check.hpp"

#include "core/planning/planner_registry.hpp"
#include "core/robot/input_error.hpp"

namespace ab::cli {

void checkPlannerNames(const ScenarioSet& set, const LoadOptions& options) {
  bool from_set = false;
  for (const Override& o : options.overrides) from_set = from_set || o.key == "planner.name";
  for (const Scenario& s : set.configs) {
    bool known = false;
    std::string names;
    for (const PlannerInfo& p : plannerRegistry()) {
      known = known || p.name == s.planner.name;
      names += (names.empty() ? "" : ", ") + std::string(p.name);
    }
    if (!known)
      throw InputError(from_set ? "--set" : set.source, 0, "planner.name",
                       "unknown planner '" + s.planner.name + "'; known: " + names +
                           " ('aislebench list planners')");
  }
}

}  // namespace ab::cli
