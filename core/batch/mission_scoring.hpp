// The pick mission's and the vision loop's columns: blocks collected and grasp outcomes from the
// simulated arm, detections matched per camera frame, and the block map against the true blocks.
#pragma once

#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "core/geom/pose2.hpp"
#include "core/mapping/occupancy_grid.hpp"
#include "core/perception/block_map.hpp"
#include "core/score/detection_score.hpp"
#include "core/score/path_quality.hpp"
#include "core/sim/arm_sim.hpp"

namespace ab {

using MetricValues = std::vector<std::pair<std::string_view, double>>;

// blocks_collected, blocks_total, blocks_reachable (core/batch/reach_analysis.hpp),
// grasp_attempts, grasp_failures, time_to_last_block_s (`last_block_s` < 0: no block reached
// the basket).
MetricValues graspScores(const ArmSim& arm, int blocks_total, int blocks_reachable,
                         double last_block_s);

// detections_*, block_loc_err_mean_m, blocks_mapped, block_map_false_entries.
MetricValues visionScores(const DetectionTotals& detections, std::span<const Block> blocks,
                          const BlockMap& map);

// loc_ate_rmse_m, loc_drift_final_m: the localiser's world-frame belief against ground truth
// at the same control steps.
MetricValues localizationScores(std::span<const Pose2> truth, std::span<const Pose2> belief);

// map_accuracy, map_coverage, map_false_obstacle_rate, map_missed_obstacle_rate: the built grid
// against the store rasterised on the same cells; coverage counts the free space reachable from
// `start`.
MetricValues mapScores(const World& store, const OccupancyGrid& built, const Pose2& start);

// plans, plan_failures, path_* (planner quality), planner_iterations, collision_checks.
MetricValues planScores(const PathQualitySummary& q);

}  // namespace ab
