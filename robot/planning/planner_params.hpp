// The built-in stack's path planning settings (planner.*; part of StackSettings): which planner
// (a registered name, with its own parameters planner.params), its budget, the smoother (a
// registered name too, with planner.smoother_params) and the configuration-space inflation.
#pragma once

#include <string>

#include "robot/api/component_params.hpp"
#include "robot/api/planner.hpp"

namespace ab {

struct PlannerParams {
  std::string name = "rrtconnect";  // a registered planner (`aislebench list components`)
  ComponentParams params;           // its own parameters, resolved against its schema at load
  // The registered path smoother and its own parameters (resolved like params).
  std::string smoother = "shortcut";
  ComponentParams smoother_params;
  // Budgets count work, never seconds; a plan stops at whichever is reached first.
  int max_iterations = 20000;          // planner loop iterations (termination-condition checks)
  int max_collision_checks = 2000000;  // state + motion checks
  double margin_m = 0.05;              // inflation beyond the footprint radius
  double goal_bias = 0.05;  // the reference project's RRT goal bias (rrt, rrt* family, rrtsharp)
  double range_m = 0.0;                // tree extension length; 0 = OMPL's default (1/5 extent)
  double rewire_factor = 1.1;          // rrt* family, rrtsharp, bit* (OMPL's default)
  int fmt_samples = 1000;              // fmt: samples drawn up front
  int batch_samples = 100;             // bitstar, abitstar: samples per batch
  int smoother_steps = 0;  // shortcut: max steps of reduceVertices/shortcutPath, 0 = auto
  int bspline_steps = 5;   // bspline: smoothBSpline passes
};

// The work budget a planner made from these settings is given (PlannerContext::budget).
inline PlanBudget planBudget(const PlannerParams& p) {
  return {p.max_iterations, p.max_collision_checks};
}

// The parameters a planner made from these settings is given: its own (planner.params) and the
// section as settings, which the built-in planners read.
inline ComponentParams plannerPartParams(const PlannerParams& p) { return partParams(p.params, p); }

}  // namespace ab
