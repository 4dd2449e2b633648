// The planner section of the schema (PlannerParams). Planner names are checked against the
// planner registry when the planner is made (core/planning); here they are text.
#include "core/scenario/fields.hpp"

namespace ab {

Table plannerFields(PlannerParams& p) {
  return {
      textField("planner.name", p.name),
      enumField("planner.smoother", p.smoother,
                {{"none", SmootherKind::None},
                 {"shortcut", SmootherKind::Shortcut},
                 {"bspline", SmootherKind::BSpline},
                 {"seed", SmootherKind::Seed}}),
      intField("planner.max_iterations", p.max_iterations, closed(1, 100000000)),
      realField("planner.margin_m", p.margin_m, nonNegative()),
      realField("planner.goal_bias", p.goal_bias, closed(0.0, 1.0)),
  };
}

}  // namespace ab
