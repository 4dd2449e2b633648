// The planners `planner.name` may select, with the facts `aislebench list planners` prints:
// asymptotic optimality (as OMPL 1.5 documents it) and whether a run is reproducible from its seed here.
#pragma once

#include <span>
#include <string_view>

namespace ab {

struct PlannerInfo {
  std::string_view name;       // scenario spelling, e.g. "rrtconnect"
  std::string_view ompl_name;  // OMPL class
  bool asymptotically_optimal = false;
  bool deterministic = false;  // false: refused by makePlanner (see `note`)
  std::string_view note;
};

std::span<const PlannerInfo> plannerRegistry();

// The entry for `name`; throws ab::InputError naming the known planners when there is none.
const PlannerInfo& findPlanner(std::string_view name);

}  // namespace ab
