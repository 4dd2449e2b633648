// A load-time check of planner.name for the commands that simulate (run, render, replay): a
// name no planner has is bad input (exit 2) before any episode starts, not an error row.
#pragma once

#include "core/scenario/load.hpp"

namespace ab::cli {

// Throws InputError naming where planner.name was set (--set or the scenario file) and the
// known planners when a configuration names a planner that does not exist.
void checkPlannerNames(const ScenarioSet& set, const LoadOptions& options);

}  // namespace ab::cli
