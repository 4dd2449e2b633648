// Path quality and its per-episode aggregation (see path_quality.hpp).
#include "sim/score/path_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ab {
namespace {

double wrapAngle(double a) {
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

}  // namespace

double obstacleDistance(const BinaryGrid& obstacles, const Eigen::Vector2d& p_m) {
  const GridGeometry& g = obstacles.geometry;
  const double u = (p_m.x() - g.origin_x_m) / g.resolution_m;
  const double v = (p_m.y() - g.origin_y_m) / g.resolution_m;
  // Outside the grid is obstacle: the border is the first bound (grid units).
  double best = std::max(0.0, std::min({u, v, g.width - u, g.height - v}));
  const int cx = static_cast<int>(std::floor(std::clamp(u, -1.0, g.width + 0.0)));
  const int cy = static_cast<int>(std::floor(std::clamp(v, -1.0, g.height + 0.0)));
  // Rings of cells at Chebyshev distance k from the point's cell are at least k - 1 away.
  for (int k = 0; k - 1 < best; ++k) {
    for (int iy = cy - k; iy <= cy + k; ++iy) {
      const int step = (iy == cy - k || iy == cy + k) ? 1 : 2 * k;
      for (int ix = cx - k; ix <= cx + k; ix += std::max(step, 1)) {
        if (!g.contains(ix, iy) || obstacles.occupied[g.index(ix, iy)] == 0) continue;
        const double dx = std::max({ix - u, 0.0, u - (ix + 1)});
        const double dy = std::max({iy - v, 0.0, v - (iy + 1)});
        // hypot only where it can lower `best`: a square clearly above best's is farther.
        if (dx * dx + dy * dy > best * best * (1.0 + 1e-9)) continue;
        best = std::min(best, std::hypot(dx, dy));
      }
    }
  }
  return best * g.resolution_m;
}

PathQuality pathQuality(std::span<const Eigen::Vector2d> path_m, double optimal_m,
                        const BinaryGrid& obstacles, double clearance_step_m) {
  PathQuality q;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  q.optimal_m = optimal_m;
  q.segments = path_m.empty() ? 0 : static_cast<int>(path_m.size()) - 1;
  double turn_rad = 0.0;
  bool have_heading = false;
  double heading = 0.0;
  double clearance_sum = 0.0;
  double weight_sum = 0.0;
  q.min_clearance_m = path_m.empty() ? nan : obstacleDistance(obstacles, path_m.front());
  for (std::size_t i = 1; i < path_m.size(); ++i) {
    const Eigen::Vector2d d = path_m[i] - path_m[i - 1];
    const double len = d.norm();
    if (len == 0.0) continue;
    q.length_m += len;
    const double h = std::atan2(d.y(), d.x());
    if (have_heading) {
      const double change = std::abs(wrapAngle(h - heading));
      turn_rad += change;
      if (change > kCuspAngleRad) ++q.cusps;
    }
    heading = h;
    have_heading = true;
    // Samples at the segment's end and evenly inside it, each standing for len / n of path.
    const int n = std::max(1, static_cast<int>(std::ceil(len / clearance_step_m)));
    for (int k = 1; k <= n; ++k) {
      const double c = obstacleDistance(obstacles, path_m[i - 1] + d * (double(k) / n));
      q.min_clearance_m = std::min(q.min_clearance_m, c);
      clearance_sum += c * (len / n);
      weight_sum += len / n;
    }
  }
  q.mean_clearance_m = weight_sum > 0.0 ? clearance_sum / weight_sum : q.min_clearance_m;
  q.aol_rad_per_m = q.length_m > 0.0 ? turn_rad / q.length_m : 0.0;
  q.ratio = optimal_m > 0.0 ? q.length_m / optimal_m : nan;
  q.below_optimal = q.ratio < 1.0 - kBelowOptimalTolerance;
  return q;
}

void PathQualityAccumulator::addSolved(const PathQuality& q, std::uint64_t iterations,
                                       std::uint64_t checks) {
  ++sum_.plans;
  ++solved_;
  sum_.below_optimal += q.below_optimal ? 1 : 0;
  sum_.path_length_m += q.length_m;
  sum_.path_optimal_m += q.optimal_m;
  if (std::isfinite(q.ratio)) {
    sum_.path_ratio += q.ratio;
    ++ratios_;
  }
  sum_.path_aol_rad_per_m += q.aol_rad_per_m;
  sum_.path_cusps += q.cusps;
  sum_.path_min_clearance_m =
      solved_ == 1 ? q.min_clearance_m : std::min(sum_.path_min_clearance_m, q.min_clearance_m);
  sum_.path_mean_clearance_m += q.mean_clearance_m;
  sum_.planner_iterations += iterations;
  sum_.collision_checks += checks;
}

void PathQualityAccumulator::addFailure(std::uint64_t iterations, std::uint64_t checks) {
  ++sum_.plans;
  ++sum_.plan_failures;
  sum_.planner_iterations += iterations;
  sum_.collision_checks += checks;
}

PathQualitySummary PathQualityAccumulator::summary() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PathQualitySummary s = sum_;
  s.path_ratio = ratios_ > 0 ? sum_.path_ratio / ratios_ : nan;
  s.path_aol_rad_per_m = solved_ > 0 ? sum_.path_aol_rad_per_m / solved_ : nan;
  s.path_mean_clearance_m = solved_ > 0 ? sum_.path_mean_clearance_m / solved_ : nan;
  if (solved_ == 0) s.path_min_clearance_m = nan;
  return s;
}

}  // namespace ab
