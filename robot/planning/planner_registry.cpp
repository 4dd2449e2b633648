// The planner table (see planner_registry.hpp). Deterministic means: planner, samplers
// (informed included), nearest-neighbour structures (seeded_nearest.hpp) and simplifier are
// seeded per plan, and the planner starts no threads.
#include "robot/planning/planner_registry.hpp"

#include <array>
#include <string>

#include "robot/api/input_error.hpp"

namespace ab {
namespace {

constexpr std::array<PlannerInfo, 10> kPlanners{{
    {"rrt", "RRT", false, true, "goal bias planner.goal_bias (the seed's planner)"},
    {"rrtconnect", "RRTConnect", false, true, "bidirectional; stops at the first solution"},
    {"rrtstar", "RRTstar", true, true, "runs the whole budget"},
    {"informedrrtstar", "InformedRRTstar", true, true,
     "informed set sampled by rejection (OMPL's direct sampler has an unseedable RNG)"},
    {"rrtsharp", "RRTsharp", true, true, "runs the whole budget"},
    {"bitstar", "BITstar", true, true, "batches of planner.batch_samples informed samples"},
    {"abitstar", "ABITstar", true, true, "advanced BIT*, same sampling as bitstar"},
    {"lazyprmstar", "LazyPRMstar", true, true, "single-threaded lazy roadmap"},
    {"fmt", "FMT", true, true, "planner.fmt_samples samples drawn up front"},
    {"prmstar", "PRMstar", true, false,
     "refused: PRM grows its roadmap in a second thread (results depend on timing); "
     "use lazyprmstar"},
}};

}  // namespace

std::span<const PlannerInfo> plannerRegistry() { return kPlanners; }

const PlannerInfo& findPlanner(std::string_view name) {
  for (const PlannerInfo& p : kPlanners)
    if (p.name == name) return p;
  // Appended piece by piece: a + b + c chains trip GCC 12's false -Wrestrict warning.
  std::string message = "unknown planner '";
  message += name;
  message += "' (known:";
  for (const PlannerInfo& p : kPlanners) {
    message += ' ';
    message += p.name;
  }
  message += ')';
  throw InputError("", 0, "planner.name", message);
}

}  // namespace ab
