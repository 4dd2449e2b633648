// Grading a program's reported plans; see plan_grading.hpp.
#include "sim/grading/plan_grading.hpp"

#include "robot/mapping/true_map.hpp"
#include "robot/planning/cspace.hpp"
#include "robot/planning/visibility_graph.hpp"

namespace ab {

GradedPlans gradePlans(const RobotKnowledge& knowledge, const StackSettings& settings,
                       std::span<const PlanReport> plans, bool keep_traces) {
  GradedPlans out;
  PathQualityAccumulator quality;
  out.quality = quality.summary();  // no plans: the counts are 0, the means NaN
  if (plans.empty()) return out;
  const StorePlan& store = knowledge.store;
  const BinaryGrid raw = rasterizeWorld(store, floorGeometry(store, settings.mapping.resolution_m));
  const VisibilityGraph graph(
      inflateGrid(raw, knowledge.robot.footprint_radius_m + settings.planner.margin_m));
  const double step_m = raw.geometry.resolution_m;
  for (const PlanReport& p : plans) {
    PlanResult r;
    if (p.solved || keep_traces) r.optimal = graph.shortestPath(p.start_m, p.goal_m);
    PathQuality smoothed, raw_quality;
    if (p.solved) {
      smoothed = pathQuality(p.smoothed_path_m, r.optimal.length_m, raw, step_m);
      quality.addSolved(smoothed, p.iterations, p.collision_checks);
    } else {
      quality.addFailure(p.iterations, p.collision_checks);
    }
    if (!keep_traces) continue;
    if (p.solved) raw_quality = pathQuality(p.raw_path_m, r.optimal.length_m, raw, step_m);
    r.solved = p.solved;
    r.status = p.status;
    r.status_code = p.status_code;
    r.raw_path_m = p.raw_path_m;
    r.smoothed_path_m = p.smoothed_path_m;
    r.iterations = p.iterations;
    r.collision_checks = p.collision_checks;
    r.smoothing_checks = p.smoothing_checks;
    r.graph_edges_m = p.graph_edges_m;
    OmplRun run = omplRun(r, raw_quality, smoothed);
    out.traces.push_back({p.t_s, p.purpose, std::move(r), std::move(run)});
  }
  out.quality = quality.summary();
  return out;
}

}  // namespace ab
