// The planner section of the schema (PlannerParams). Planner and smoother names and their own
// parameters are checked against the component registry after parsing (validate.cpp); here they
// are text.
#include "sim/scenario/fields.hpp"

namespace ab {

Table plannerFields(PlannerParams& p) {
  return {
      textField("planner.name", p.name),
      componentParamsField("planner.params", p.params),
      textField("planner.smoother", p.smoother),
      componentParamsField("planner.smoother_params", p.smoother_params),
      intField("planner.max_iterations", p.max_iterations, closed(1, 100000000)),
      intField("planner.max_collision_checks", p.max_collision_checks, closed(1, 2000000000)),
      realField("planner.margin_m", p.margin_m, nonNegative()),
      realField("planner.goal_bias", p.goal_bias, closed(0.0, 1.0)),
      realField("planner.range_m", p.range_m, nonNegative()),
      realField("planner.rewire_factor", p.rewire_factor, closed(1.0, 100.0)),
      intField("planner.fmt_samples", p.fmt_samples, closed(2, 10000000)),
      intField("planner.batch_samples", p.batch_samples, closed(1, 10000000)),
      intField("planner.smoother_steps", p.smoother_steps, closed(0, 100000000)),
      intField("planner.bspline_steps", p.bspline_steps, closed(0, 1000)),
  };
}

}  // namespace ab
