// The mission's path planning for the base: seeded plans of the registered planner planner.name
// (OMPL's, the exact visibility-graph planner or a user's) on the configuration
// space of the store plan the robot is given (walls, shelves, tables; never blocks or items),
// inflated by the footprint radius + planner.margin_m, each scored against the exact shortest
// path in the same space (path_* columns) and kept for pictures when asked.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geom/grid_map.hpp"
#include "core/planning/ompl_benchmark_log.hpp"
#include "core/planning/plan.hpp"
#include "core/planning/visibility_graph.hpp"
#include "core/rng/rng.hpp"
#include "core/robot/components.hpp"
#include "core/robot/robot_knowledge.hpp"
#include "core/score/path_quality.hpp"

namespace ab {

// One plan the robot made (world frame), kept for pictures.
struct PlanTrace {
  double t_s = 0.0;
  // "explore" (to a frontier goal), "pregrasp" (to a block) or "query" (plan_queries)
  std::string purpose;
  PlanResult plan;  // raw, smoothed and exact paths, and the planner's tree or roadmap
  OmplRun ompl;     // the same plan as a run of OMPL's benchmark log (--ompl-log)
};

class BasePlanner {
 public:
  // `seed` drives every plan (plan k gets the k-th draw of its stream); `keep_plans` keeps each
  // PlanResult for plans(), with the planner's tree except for bitstar/abitstar (OMPL 1.5.2's
  // BITstar::getPlannerData fills a function-local static set: not safe beside other workers).
  // `components` gives the planner (planner.name, checked when the scenario was loaded).
  BasePlanner(const RobotKnowledge& knowledge, std::uint64_t seed, bool keep_plans,
              const Components& components);

  // The path to follow (smoothed, world frame, from the start point to the goal), or nullopt
  // when the planner found no exact solution within its budget. A start a little inside the
  // inflated space (the belief drifts, the base brushes a corner) is first moved to the nearest
  // valid point within max_start_shift_m; that point then begins the path.
  std::optional<std::vector<Eigen::Vector2d>> plan(const Eigen::Vector2d& from_m,
                                                   const Eigen::Vector2d& goal_m, double t_s,
                                                   const std::string& purpose);

  // The nearest valid point within `radius_m` (itself when valid), or nullopt.
  std::optional<Eigen::Vector2d> nearestValid(const Eigen::Vector2d& p_m, double radius_m) const;
  bool valid(const Eigen::Vector2d& p_m) const;
  const BinaryGrid& cspace() const { return graph_.cspace(); }
  const BinaryGrid& obstacles() const { return raw_; }
  PathQualitySummary quality() const { return quality_.summary(); }
  std::vector<PlanTrace>& plans() { return plans_; }

  static constexpr double max_start_shift_m = 0.5;

 private:
  PlannerParams params_;
  BinaryGrid raw_;
  VisibilityGraph graph_;
  std::unique_ptr<Planner> planner_;  // made once per episode, for graph_'s space
  Rng rng_;  // one draw per plan
  bool keep_plans_;
  bool collect_graph_;
  PathQualityAccumulator quality_;
  std::vector<PlanTrace> plans_;
};

}  // namespace ab
