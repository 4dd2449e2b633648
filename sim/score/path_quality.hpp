// Planner quality of one path (Bench-MR, Heiden et al. RA-L 2021; OMPL benchmark) against the
// exact shortest path, and its aggregation over the plans of one episode.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>

#include "robot/geom/grid_map.hpp"

namespace ab {

struct PathQuality {
  double length_m = 0.0;       // polyline length
  double optimal_m = 0.0;      // the exact shortest path between the same points
  double ratio = 0.0;          // length / optimal (NaN when optimal is 0 or unknown)
  bool below_optimal = false;  // ratio < 1 - 1e-6: a flag, never clamped away
  double aol_rad_per_m = 0.0;  // angle over length: Σ|heading change at vertices| / length
  int cusps = 0;               // vertices where the heading turns by more than 60°
  // Clearance: distance from the robot's centre on the path to the nearest obstacle cell
  // (closed square; outside the grid is obstacle) of the map given, sampled at the vertices
  // and at most `clearance_step_m` apart along the segments. On the raw (uninflated) map this
  // is the centre's distance to obstacles; subtract the footprint radius for the physical gap.
  double min_clearance_m = 0.0;
  double mean_clearance_m = 0.0;  // arc-length weighted mean over the samples
  int segments = 0;
};

inline constexpr double kCuspAngleRad = 1.0471975511965976;  // 60°, Bench-MR
inline constexpr double kBelowOptimalTolerance = 1e-6;

// Heading changes of zero-length segments are skipped. A path of < 2 points has length 0.
PathQuality pathQuality(std::span<const Eigen::Vector2d> path_m, double optimal_m,
                        const BinaryGrid& obstacles, double clearance_step_m);

// Distance from p_m to the nearest obstacle cell of `obstacles` (0 inside one).
double obstacleDistance(const BinaryGrid& obstacles, const Eigen::Vector2d& p_m);

// Per-episode aggregate of the plans made (CSV columns plans, plan_failures, path_*).
struct PathQualitySummary {
  int plans = 0;                       // plans attempted
  int plan_failures = 0;               // plans without an exact solution
  int below_optimal = 0;               // solved plans flagged below the optimum
  double path_length_m = 0.0;          // sum over solved plans
  double path_optimal_m = 0.0;         // sum over solved plans
  double path_ratio = 0.0;             // mean of per-plan ratios over solved plans (NaN when none)
  double path_aol_rad_per_m = 0.0;     // mean over solved plans (NaN when none)
  int path_cusps = 0;                  // sum over solved plans
  double path_min_clearance_m = 0.0;   // min over solved plans (NaN when none)
  double path_mean_clearance_m = 0.0;  // mean of per-plan means (NaN when none)
  std::uint64_t planner_iterations = 0;  // sum over all plans
  std::uint64_t collision_checks = 0;    // sum over all plans
};

class PathQualityAccumulator {
 public:
  void addSolved(const PathQuality& q, std::uint64_t iterations, std::uint64_t checks);
  void addFailure(std::uint64_t iterations, std::uint64_t checks);
  PathQualitySummary summary() const;

 private:
  PathQualitySummary sum_;
  int solved_ = 0;
  int ratios_ = 0;  // solved plans with a finite ratio
};

}  // namespace ab
