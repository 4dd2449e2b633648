// Mission and vision columns; see mission_scoring.hpp.
#include "sim/grading/mission_scoring.hpp"

#include <limits>
#include <stdexcept>
#include <string>

#include "robot/mapping/true_map.hpp"
#include "sim/score/ate.hpp"
#include "sim/score/drift.hpp"
#include "sim/score/map_score.hpp"

namespace ab {

MetricValues graspScores(const ArmSim& arm, int blocks_total, int blocks_reachable,
                         double last_block_s) {
  int failures = 0;
  for (const GraspOutcome& g : arm.graspOutcomes()) failures += !g.success;
  return {
      {"blocks_collected", arm.blocksInBasket()},
      {"blocks_total", blocks_total},
      {"blocks_reachable", blocks_reachable},
      {"grasp_attempts", static_cast<double>(arm.graspOutcomes().size())},
      {"grasp_failures", failures},
      {"time_to_last_block_s",
       last_block_s >= 0.0 ? last_block_s : std::numeric_limits<double>::quiet_NaN()},
  };
}

MetricValues detectionScores(const DetectionTotals& detections) {
  return {
      {"detections_tp", static_cast<double>(detections.tp)},
      {"detections_fp", static_cast<double>(detections.fp)},
      {"detections_fn", static_cast<double>(detections.fn)},
  };
}

MetricValues blockMapScores(std::span<const Block> blocks, std::span<const BlockBelief> beliefs) {
  std::vector<Eigen::Vector3d> truth;
  for (const Block& b : blocks) truth.emplace_back(b.center_m[0], b.center_m[1], b.center_m[2]);
  std::vector<Eigen::Vector3d> mapped;
  for (const BlockBelief& b : beliefs) mapped.push_back(b.position_m);
  const MapScore s = scoreBlockMap(truth, mapped);
  return {
      {"block_loc_err_mean_m", s.loc_err_mean_m},
      {"blocks_mapped", s.blocks_mapped},
      {"block_map_false_entries", s.false_entries},
  };
}

MetricValues localizationScores(std::span<const Pose2> truth, std::span<const Pose2> belief) {
  if (truth.empty()) return {};
  return {{"loc_ate_rmse_m", ateRmse2D(truth, belief)},
          {"loc_drift_final_m", finalDrift(truth, belief).distance_m}};
}

MetricValues mapScores(const World& store, const CellMap& built, const Pose2& start) {
  if (built.cells.size() != built.geometry.cells())
    throw std::runtime_error("the reported map has " + std::to_string(built.cells.size()) +
                             " cells, its geometry " + std::to_string(built.geometry.cells()));
  const BinaryGrid truth = rasterizeWorld(store, built.geometry);
  BinaryGrid estimate;
  estimate.geometry = built.geometry;
  std::vector<std::uint8_t> observed(built.cells.size());
  estimate.occupied.resize(built.cells.size());
  for (std::size_t i = 0; i < built.cells.size(); ++i) {
    estimate.occupied[i] = built.cells[i] == Cell::Occupied ? 1 : 0;
    observed[i] = built.cells[i] != Cell::Unknown ? 1 : 0;
  }
  const MapScores m =
      scoreMap(truth, estimate, observed, reachableFree(truth, start.x_m, start.y_m));
  return {{"map_accuracy", m.accuracy},
          {"map_coverage", m.coverage},
          {"map_false_obstacle_rate", m.false_obstacle_rate},
          {"map_missed_obstacle_rate", m.missed_obstacle_rate}};
}

MetricValues planScores(const PathQualitySummary& q) {
  return {
      {"plans", q.plans},
      {"plan_failures", q.plan_failures},
      {"path_length_m", q.path_length_m},
      {"path_optimal_m", q.path_optimal_m},
      {"path_ratio", q.path_ratio},
      {"plans_below_optimal", q.below_optimal},
      {"path_aol_rad_per_m", q.path_aol_rad_per_m},
      {"path_cusps", q.path_cusps},
      {"path_min_clearance_m", q.path_min_clearance_m},
      {"path_mean_clearance_m", q.path_mean_clearance_m},
      {"planner_iterations", static_cast<double>(q.planner_iterations)},
      {"collision_checks", static_cast<double>(q.collision_checks)},
  };
}

}  // namespace ab
