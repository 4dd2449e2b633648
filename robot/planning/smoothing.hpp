// Path smoothing, the built-in smoothers' methods (planner.smoother; builtin_smoothers.hpp
// registers them): OMPL's shortcutting, OMPL's B-spline and the reference project's idea. Every
// method keeps the path valid in the configuration space.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "robot/geom/grid_map.hpp"
#include "robot/planning/grid_validity.hpp"
#include "robot/planning/planner_params.hpp"

namespace ab {

// The reference project's smoothing as we read its report ("checks if it is moving Tiago closer to
// the goal or not. If it is, it plots that point"): walk the path and drop every vertex that is not
// closer to the goal than the last kept one, provided the segment that replaces it is free.
// Start and goal are always kept.
std::vector<Eigen::Vector2d> goalProgressSmooth(
    const std::vector<Eigen::Vector2d>& path,
    const std::function<bool(const Eigen::Vector2d&, const Eigen::Vector2d&)>& segment_free);

// The methods on `cspace` (world metres); a path of fewer than three points is returned as it
// is. Randomness only from `simplifier_seed`; checks are added to `counters`.
//   shortcut: PathSimplifier::reduceVertices then shortcutPath (params.smoother_steps, 0 = auto);
//   bspline:  PathSimplifier::smoothBSpline (params.bspline_steps passes);
//   goal_progress: goalProgressSmooth above, its segments checked exactly.
std::vector<Eigen::Vector2d> shortcutSmooth(const BinaryGrid& cspace,
                                            const std::vector<Eigen::Vector2d>& path,
                                            const PlannerParams& params,
                                            std::uint32_t simplifier_seed, CheckCounters& counters);
std::vector<Eigen::Vector2d> bsplineSmooth(const BinaryGrid& cspace,
                                           const std::vector<Eigen::Vector2d>& path,
                                           const PlannerParams& params,
                                           std::uint32_t simplifier_seed, CheckCounters& counters);
std::vector<Eigen::Vector2d> goalProgressSmooth(const BinaryGrid& cspace,
                                                const std::vector<Eigen::Vector2d>& path,
                                                const PlannerParams& params,
                                                std::uint32_t simplifier_seed,
                                                CheckCounters& counters);

}  // namespace ab
