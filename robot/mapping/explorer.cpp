// Frontier and wander goal selection; see explorer.hpp.
#include "robot/mapping/explorer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/mapping/frontiers.hpp"
#include "robot/mapping/grid_search.hpp"
#include "robot/mapping/likelihood_field.hpp"
#include "robot/mapping/ray_traversal.hpp"

namespace ab {
namespace {

// Blocked = not known free, or within the inflation radius of an occupied or unknown cell: the
// robot drives only where it has seen that its footprint fits.
BinaryGrid passable(const CellMap& map, double radius_m) {
  BinaryGrid inflated = inflate(unknownAsObstacle(map), radius_m);
  for (std::size_t i = 0; i < map.cells.size(); ++i)
    inflated.occupied[i] |= map.cells[i] != Cell::Free ? 1 : 0;
  return inflated;
}

Eigen::Vector2d centre(const GridGeometry& g, std::size_t i) {
  return {g.centerX(static_cast<int>(i % g.width)), g.centerY(static_cast<int>(i / g.width))};
}

bool clearSegment(const BinaryGrid& blocked, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  bool clear = true;
  traverseCells(blocked.geometry, a.x(), a.y(), b.x(), b.y(),
                [&](int ix, int iy) { clear = clear && !blocked.blocked(ix, iy); });
  return clear;
}

// Greedy string pulling along the cell path.
std::vector<Eigen::Vector2d> taut(const BinaryGrid& blocked,
                                  const std::vector<Eigen::Vector2d>& path) {
  std::vector<Eigen::Vector2d> out;
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = i + 1;
    while (j + 1 < path.size() && clearSegment(blocked, path[i], path[j + 1])) ++j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace

Explorer::Explorer(const ExplorationParams& params, FrontierGoal rule, std::uint64_t seed)
    : params_(params), rule_(rule), rng_(seed) {}

ExplorationGoal Explorer::next(const CellMap& map, const Pose2& pose) {
  const GridGeometry& g = map.geometry;
  ExplorationGoal out;
  const BinaryGrid blocked = passable(map, params_.inflation_radius_m);
  const int radius_cells = static_cast<int>(std::ceil(params_.inflation_radius_m / g.resolution_m));
  const std::int64_t start =
      nearestFreeCell(blocked, g.cellX(pose.x_m), g.cellY(pose.y_m), 3 * std::max(1, radius_cells));
  const std::vector<FrontierCluster> clusters = frontierClusters(map, params_.min_frontier_cells);
  out.frontiers = static_cast<int>(clusters.size());
  if (start < 0) {
    out.done = true;
    return out;
  }
  const int sx = static_cast<int>(start % g.width), sy = static_cast<int>(start / g.width);
  // Reachability first (a flood fill, cheaper than path distances): it picks the candidates.
  search_.reach(blocked, sx, sy, reached_);
  const PathField& field = field_;
  const Eigen::Vector2d robot(pose.x_m, pose.y_m);
  // Within min_goal_distance_m of the robot or an earlier goal. The squared distance decides
  // unless it lies within rounding of the limit's square; there the distance itself does.
  const double lim = params_.min_goal_distance_m, lim2_lo = lim * lim * (1.0 - 1e-9),
               lim2_hi = lim * lim * (1.0 + 1e-9);
  const auto near = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    const double d2 = (p - q).squaredNorm();
    return d2 < lim2_lo || (d2 <= lim2_hi && (p - q).norm() < lim);
  };
  auto skipped = [&](const Eigen::Vector2d& p) {
    if (near(p, robot)) return true;
    for (const Eigen::Vector2d& e : earlier_goals_)
      if (near(p, e)) return true;
    return false;
  };

  std::int64_t goal = -1;
  // A cluster's candidate goals: reachable cells within the inflation radius plus two cells of
  // one of its cells (the frontier itself borders unknown space, so it is never reachable).
  const int reach_cells = radius_cells + 2;
  // The disk's offsets, once per call instead of once per frontier cell.
  std::vector<std::pair<int, int>> disk;
  for (int dy = -reach_cells; dy <= reach_cells; ++dy)
    for (int dx = -reach_cells; dx <= reach_cells; ++dx)
      if (dx * dx + dy * dy <= reach_cells * reach_cells) disk.emplace_back(dx, dy);
  // All zero between calls (each cluster clears what it set); sized on the first call.
  if (candidate_.size() != g.cells()) candidate_.assign(g.cells(), 0);
  chosen_.clear();
  for (const FrontierCluster& c : clusters) {
    std::int64_t cell = -1;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t f : c.cells) {
      const int fx = static_cast<int>(f % g.width), fy = static_cast<int>(f / g.width);
      for (const auto& [dx, dy] : disk) {
        const int ix = fx + dx, iy = fy + dy;
        if (!g.contains(ix, iy)) continue;
        const std::size_t i = g.index(ix, iy);
        if (candidate_[i] || !reached_[i]) continue;
        candidate_[i] = 1;  // each cell is judged once per cluster
        judged_.push_back(i);
        const Eigen::Vector2d p(g.centerX(ix), g.centerY(iy));
        const double d = (p - c.centroid_m).norm();
        // Only a cell that would become the nearest is tested for a skipped goal: the same
        // choice as testing every cell, without a pass over the earlier goals for each.
        if (!(d < nearest || (d == nearest && static_cast<std::int64_t>(i) < cell))) continue;
        if (skipped(p)) continue;
        nearest = d;
        cell = static_cast<std::int64_t>(i);
      }
    }
    // Clearing only the judged cells: a full clear per cluster cost O(cells).
    for (std::size_t i : judged_) candidate_[i] = 0;
    judged_.clear();
    if (cell >= 0) chosen_.push_back(cell);
  }
  // Path distances: nearest frontier needs them only up to the nearest chosen cell (every
  // farther cell scores lower); the other strategies everywhere.
  if (rule_ == FrontierGoal::Nearest) {
    if (target_.size() != g.cells()) target_.assign(g.cells(), 0);
    for (std::int64_t c : chosen_) target_[static_cast<std::size_t>(c)] = 1;
    search_.runToNearest(blocked, sx, sy, target_, field_);
    for (std::int64_t c : chosen_) target_[static_cast<std::size_t>(c)] = 0;
  } else {
    search_.run(blocked, sx, sy, field_);
  }
  double best = -std::numeric_limits<double>::infinity();
  for (std::int64_t cell : chosen_) {
    const double path_m = field.distance_m[static_cast<std::size_t>(cell)];
    double score = -path_m;
    if (rule_ == FrontierGoal::InformationGain) {
      const Eigen::Vector2d p = centre(g, static_cast<std::size_t>(cell));
      score = unknownWithin(map, p.x(), p.y(), params_.gain_radius_m) / (1.0 + path_m);
    }
    if (score > best) {
      best = score;
      goal = cell;
    }
  }
  if (goal < 0) {
    out.done = true;
    return out;
  }
  if (rule_ == FrontierGoal::Wander) {
    // The reference project's aimless RRT: extend from the reachable set towards a uniform random
    // sample.
    const double x = rng_.uniform(g.origin_x_m, g.origin_x_m + g.width * g.resolution_m);
    const double y = rng_.uniform(g.origin_y_m, g.origin_y_m + g.height * g.resolution_m);
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < g.cells(); ++i) {
      if (!reached_[i] || skipped(centre(g, i))) continue;
      const double d = (centre(g, i) - Eigen::Vector2d(x, y)).squaredNorm();
      if (d < nearest) {
        nearest = d;
        goal = static_cast<std::int64_t>(i);
      }
    }
  }
  const std::size_t gi = static_cast<std::size_t>(goal);
  out.goal_m = centre(g, gi);
  out.path = extractPath(field, gi);
  out.waypoints = taut(blocked, out.path);
  out.path_m = field.distance_m[gi];
  earlier_goals_.push_back(out.goal_m);
  return out;
}

}  // namespace ab
