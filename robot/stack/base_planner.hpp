// The mission's path planning for the base: seeded plans of the registered planner planner.name
// (OMPL's, the exact visibility-graph planner or a user's) on the configuration
// space of the store plan the robot is given (walls, shelves, tables; never blocks or items),
// inflated by the footprint radius + planner.margin_m. Every plan is kept as the robot reports
// it (robot/api/robot_report.hpp); the episode scores them.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot/api/components.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/api/robot_report.hpp"
#include "robot/geom/grid_map.hpp"
#include "robot/planning/plan.hpp"
#include "robot/planning/visibility_graph.hpp"
#include "robot/rng/rng.hpp"
#include "robot/stack/stack_settings.hpp"

namespace ab {

class BasePlanner {
 public:
  // `seed` drives every plan (plan k gets the k-th draw of its stream); `keep_plans` keeps each
  // plan's tree or roadmap too, except for bitstar/abitstar (OMPL 1.5.2's
  // BITstar::getPlannerData fills a function-local static set: not safe beside other workers).
  // `components` gives the planner (planner.name) and the path smoother (planner.smoother), both
  // checked when the scenario was loaded and made with the planner section of `settings` as
  // their settings; the grid's resolution is mapping's.
  BasePlanner(const RobotKnowledge& knowledge, const StackSettings& settings, std::uint64_t seed,
              bool keep_plans, const Components& components);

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
  // Every plan made so far, in order.
  const std::vector<PlanReport>& plans() const { return plans_; }

  static constexpr double max_start_shift_m = 0.5;

 private:
  PlannerParams params_;
  ComponentParams planner_params_;  // planner.params, the section as settings: the planner's
  ComponentParams smoother_params_;  // planner.smoother_params, the section as settings
  BinaryGrid raw_;
  VisibilityGraph graph_;
  std::unique_ptr<Planner> planner_;        // made once per episode, for graph_'s space
  std::unique_ptr<PathSmoother> smoother_;  // the same
  Rng rng_;                                 // one draw per plan
  bool collect_graph_;
  std::vector<PlanReport> plans_;
};

}  // namespace ab
