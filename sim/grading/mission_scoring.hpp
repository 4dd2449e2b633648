// The pick mission's and the vision loop's columns: blocks collected and grasp outcomes from the
// simulated arm, and what a program reports (robot/api/robot_report.hpp) against the truth:
// detections matched per camera frame, its block map, its map, its pose.
#pragma once

#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "robot/api/robot_report.hpp"
#include "robot/geom/cell_map.hpp"
#include "robot/geom/pose2.hpp"
#include "sim/score/detection_score.hpp"
#include "sim/score/path_quality.hpp"
#include "sim/world/arm_sim.hpp"

namespace ab {

using MetricValues = std::vector<std::pair<std::string_view, double>>;

// blocks_collected, blocks_total, blocks_reachable (sim/grading/reach_analysis.hpp),
// grasp_attempts, grasp_failures, time_to_last_block_s (`last_block_s` < 0: no block reached
// the basket).
MetricValues graspScores(const ArmSim& arm, int blocks_total, int blocks_reachable,
                         double last_block_s);

// detections_tp, detections_fp, detections_fn: the program's detections matched per frame.
MetricValues detectionScores(const DetectionTotals& detections);

// block_loc_err_mean_m, blocks_mapped, block_map_false_entries: the blocks the program believes
// are in the store against the true ones.
MetricValues blockMapScores(std::span<const Block> blocks, std::span<const BlockBelief> beliefs);

// loc_ate_rmse_m, loc_drift_final_m: the localiser's world-frame belief against ground truth
// at the same control steps.
MetricValues localizationScores(std::span<const Pose2> truth, std::span<const Pose2> belief);

// map_accuracy, map_coverage, map_false_obstacle_rate, map_missed_obstacle_rate: the program's
// map (its observed cells: not Unknown) against the store rasterised on the same cells;
// coverage counts the free space reachable from `start`.
MetricValues mapScores(const World& store, const CellMap& built, const Pose2& start);

// plans, plan_failures, path_* (planner quality), planner_iterations, collision_checks.
MetricValues planScores(const PathQualitySummary& q);

}  // namespace ab
