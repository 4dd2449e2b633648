// What a robot program reports it believes, in plain data: the episode scores every program
// on these reports alone (the built-in stack fills them as any other program does). Every item
// is optional: what a program does not report leaves its columns empty. Two reports, filled
// when the episode asks: StepReport after every control step (cheap items), BeliefReport when
// a run ends (and for a kept trace's map snapshots), holding the costly ones.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "robot/geom/cell_map.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

// A block the program found in a camera frame, at its pixel (u right, v down).
struct PixelDetection {
  double u_px = 0.0;
  double v_px = 0.0;
};

// The blocks the program found in one camera frame (`t_s`: the frame's own stamp). Matched by
// the episode against the blocks visible in that frame (detections_tp/fp/fn).
struct FrameDetections {
  double t_s = 0.0;
  std::vector<PixelDetection> found;
};

// Filled after every control step.
struct StepReport {
  // Dead-reckoned pose in the run's odometry frame (drift, ATE, RPE, UMBmark).
  std::optional<Pose2> odometry_pose;
  // Pose in the store's frame (loc_ate_rmse_m, loc_drift_final_m).
  std::optional<Pose2> world_pose;
  // Waypoints of the mission's route reached so far in this run (waypoints_reached).
  std::optional<int> waypoints_reached;
  // The detections of the camera frame the program examined in this step, if it did.
  std::optional<FrameDetections> detections;
  // What the program is doing, in a word, for a replay ("move", "grasp", ...; empty: nothing).
  std::string activity;
};

// A block the program believes is in the store (world frame, its centre).
struct BlockBelief {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

// One path the program planned (world frame), with the planner's own statistics. The episode
// scores a solved plan against the exact shortest path between `start_m` and `goal_m` on the
// store plan inflated by the robot's footprint and planner.margin_m (the path_* columns).
struct PlanReport {
  double t_s = 0.0;
  std::string purpose;  // what it was for ("explore", "pregrasp", "query", ...)
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
  bool solved = false;  // an exact solution: the path ends at the goal
  std::string status;   // the planner's status text, e.g. "Exact solution"
  int status_code = 0;  // OMPL's PlannerStatus::StatusType, for --ompl-log (0 when not OMPL)
  std::vector<Eigen::Vector2d> raw_path_m;       // as the planner returned it
  std::vector<Eigen::Vector2d> smoothed_path_m;  // the path to follow (raw when unsmoothed)
  std::uint64_t iterations = 0;                  // planner iterations
  std::uint64_t collision_checks = 0;            // the planner's state and motion checks
  std::uint64_t smoothing_checks = 0;            // the smoother's checks
  // The planner's tree or roadmap, for pictures (may stay empty).
  std::vector<std::array<Eigen::Vector2d, 2>> graph_edges_m;
};

// Filled when a run ends (the episode then scores the last run's report) and, when a trace is
// kept, at the replay's map snapshots.
struct BeliefReport {
  // Set by the episode for a replay's map snapshot: only `map` and `blocks` are read then, so
  // a program may skip the rest.
  bool snapshot = false;
  // The program's occupancy map of the store (map_accuracy, map_coverage, map_*_rate).
  std::optional<CellMap> map;
  // The blocks it has mapped (block_loc_err_mean_m, blocks_mapped, block_map_false_entries).
  std::optional<std::vector<BlockBelief>> blocks;
  // Every path it planned in the episode so far (plans, plan_failures, path_*, planner_*).
  std::optional<std::vector<PlanReport>> plans;
  // The route it chose and drove (world frame), when the mission gives none: the cross-track
  // error is scored against it.
  std::vector<Eigen::Vector2d> driven_route_m;
  // Goals it chose while exploring, in order (pictures only).
  std::vector<Eigen::Vector2d> exploration_goals_m;
};

}  // namespace ab
