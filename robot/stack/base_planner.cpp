// The base's path planning on the store plan; see base_planner.hpp.
#include "robot/stack/base_planner.hpp"

#include <cmath>
#include <stdexcept>

#include "robot/mapping/true_map.hpp"
#include "robot/planning/cspace.hpp"
#include "robot/stack/block_perception.hpp"

namespace ab {
namespace {

BinaryGrid planGrid(const StorePlan& plan, const MappingParams& mapping) {
  return rasterizeWorld(plan, floorGeometry(plan, mapping.resolution_m));
}

}  // namespace

BasePlanner::BasePlanner(const RobotKnowledge& knowledge, const StackSettings& settings,
                         std::uint64_t seed, bool keep_plans, const Components& components)
    : params_(settings.planner),
      planner_params_(plannerPartParams(params_)),
      smoother_params_(partParams(params_.smoother_params, params_)),
      raw_(planGrid(knowledge.store, settings.mapping)),
      graph_(inflateGrid(raw_, knowledge.robot.footprint_radius_m + params_.margin_m)),
      planner_(components.planners.make("planner", params_.name,
                                        {graph_.cspace(), planner_params_, planBudget(params_)})),
      smoother_(components.smoothers.make("path smoother", params_.smoother,
                                          {graph_.cspace(), smoother_params_})),
      rng_(seed, Stream::Stack),
      collect_graph_(keep_plans && params_.name != "bitstar" && params_.name != "abitstar") {}

bool BasePlanner::valid(const Eigen::Vector2d& p_m) const {
  return pointFreeWorld(graph_.cspace(), p_m);
}

std::optional<Eigen::Vector2d> BasePlanner::nearestValid(const Eigen::Vector2d& p_m,
                                                         double radius_m) const {
  if (valid(p_m)) return p_m;
  // Free cell centres in rings of growing radius; the first ring with one gives the nearest
  // (up to half a cell), ties to the first in scan order.
  const GridGeometry& g = graph_.cspace().geometry;
  const int cx = g.cellX(p_m.x()), cy = g.cellY(p_m.y());
  const int rings = static_cast<int>(std::ceil(radius_m / g.resolution_m));
  for (int r = 1; r <= rings; ++r) {
    std::optional<Eigen::Vector2d> best;
    double best_d = radius_m;
    for (int iy = cy - r; iy <= cy + r; ++iy)
      for (int ix = cx - r; ix <= cx + r; ++ix) {
        if (std::max(std::abs(ix - cx), std::abs(iy - cy)) != r) continue;
        if (!g.contains(ix, iy) || graph_.cspace().blocked(ix, iy)) continue;
        const Eigen::Vector2d c(g.origin_x_m + (ix + 0.5) * g.resolution_m,
                                g.origin_y_m + (iy + 0.5) * g.resolution_m);
        const double d = (c - p_m).norm();
        if (d <= best_d) {
          best_d = d;
          best = c;
        }
      }
    if (best) return best;
  }
  return std::nullopt;
}

std::optional<std::vector<Eigen::Vector2d>> BasePlanner::plan(const Eigen::Vector2d& from_m,
                                                              const Eigen::Vector2d& goal_m,
                                                              double t_s,
                                                              const std::string& purpose) {
  PlanRequest request;
  request.start_m = nearestValid(from_m, max_start_shift_m).value_or(from_m);
  request.goal_m = goal_m;
  request.seed = rng_.next();
  request.collect_graph = collect_graph_;
  request.exact_reference = false;
  PlanResult r;
  try {
    r = planPath(graph_, *planner_, *smoother_, params_, request);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    const bool named = what.rfind("planner '", 0) == 0 || what.rfind("path smoother '", 0) == 0;
    throw std::runtime_error(named ? what : "planner '" + params_.name + "': " + what);
  }
  PlanReport report;
  report.t_s = t_s;
  report.purpose = purpose;
  report.start_m = request.start_m;
  report.goal_m = request.goal_m;
  report.solved = r.solved;
  report.status = std::move(r.status);
  report.status_code = r.status_code;
  report.iterations = r.iterations;
  report.collision_checks = r.collision_checks;
  report.smoothing_checks = r.smoothing_checks;
  report.graph_edges_m = std::move(r.graph_edges_m);
  std::optional<std::vector<Eigen::Vector2d>> path;
  if (r.solved) path = r.smoothed_path_m;
  report.raw_path_m = std::move(r.raw_path_m);
  report.smoothed_path_m = std::move(r.smoothed_path_m);
  plans_.push_back(std::move(report));
  return path;
}

}  // namespace ab
