// The autonomous pick mission (mission.strategy: autonomous): explore the store with frontier
// goals while the camera maps blocks; whenever a mapped block is a target, plan to a pre-grasp
// pose beside its shelf, drive there, turn the head to it, take a close look (a fresh sighting
// relative to where the base stands now, so drift since the block was first mapped cancels),
// grasp it by IK, drop it in the basket, and go on until exploration is over and every mapped
// block was tried, or time runs out. It decides; RobotStack runs the arm and keeps the beliefs.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot/api/commands.hpp"
#include "robot/api/exploration_strategy.hpp"
#include "robot/api/readings.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/arm/grasp_machine.hpp"
#include "robot/mapping/occupancy_grid.hpp"
#include "robot/stack/base_planner.hpp"
#include "robot/stack/block_perception.hpp"
#include "robot/stack/block_targets.hpp"
#include "robot/stack/route_follower.hpp"
#include "robot/stack/view_coverage.hpp"

namespace ab {

// What the mission reads each control step.
struct MissionView {
  double t_s = 0.0;
  Pose2 pose;  // the world-frame belief
  WheelSpeeds measured;
  const OccupancyGrid* map = nullptr;  // the built map (mapping.enabled)
  const BlockPerception* perception = nullptr;
  ArmReading arm;                    // the arm's joint readings
  int grasp_closings = 0;            // gripper closings so far (GraspMachine::attempts)
  bool last_grasp_believed = false;  // the gripper stalled on something in the last closing
};

struct MissionOutput {
  WheelCommand wheels;
  std::optional<GraspRequest> grasp;  // start this grasp now (the base is commanded to rest)
  std::optional<HeadCommand> head;
  std::optional<ArmCommand> arm;
};

class AutonomousMission {
 public:
  // `base_height_m`: base_link above the floor (block heights are world z). The seeds drive the
  // planner's and the exploration strategy's draws. `keep_plans`: keep every plan for pictures.
  // The controller (control.controller), the path smoother (planner.smoother) and the
  // exploration strategy (exploration.strategy) come from `components`. `settings` (the built-in
  // stack's sections) must outlive the mission, as `knowledge`.
  AutonomousMission(const RobotKnowledge& knowledge, const StackSettings& settings,
                    double base_height_m, std::uint64_t plan_seed, std::uint64_t explore_seed,
                    bool keep_plans, const Components& components = builtinComponents());

  // One control step while no grasp runs; mission events are appended to `events`.
  MissionOutput step(const MissionView& view, std::vector<std::string>& events);

  // The safety layer backed the base off an obstacle: a leg under way is planned again from
  // here; after control.safety.stops_per_leg stops before a leg ends, its block counts a failed
  // attempt and the mission decides anew.
  void replan(const MissionView& view, std::vector<std::string>& events);
  bool finished() const { return phase_ == Phase::Finished; }
  // Still exploring: the built map decides goals (afterwards only the plan is planned on).
  bool exploring() const { return exploring_; }
  // A head-camera frame from `pose` with the head panned by `pan_rad` could change what the
  // mission knows: the close look, an unseen shelf front or a block still being confirmed in
  // view (the stack's SensingSchedule asks, once per camera period).
  bool frameCanInform(const Pose2& pose, double pan_rad, const BlockMap& map) const;
  BasePlanner& planner() { return planner_; }
  const BasePlanner& planner() const { return planner_; }
  const std::vector<Eigen::Vector2d>& explorationGoals() const { return goals_; }
  // Every leg's planned path, joined in the order driven (for cross-track error).
  const std::vector<Eigen::Vector2d>& drivenPaths() const { return driven_; }

 private:
  enum class Phase { Decide, Drive, Look, Grasp, Stow, Finished };

  void decide(const MissionView& view, std::vector<std::string>& events);
  bool goForBlock(const MissionView& view, std::vector<std::string>& events);
  bool explore(const MissionView& view, std::vector<std::string>& events);
  // The strategy's next goal; what it throws names it.
  ExplorationGoal nextGoal(const CellMap& map, const Pose2& pose);
  // A path to a pre-grasp pose whose last segment runs along the shelf front (through the
  // approach point, autonomy.approach_m), or nullopt.
  std::optional<std::vector<Eigen::Vector2d>> planToPregrasp(const MissionView& view,
                                                             const Pose2& pose);
  void startLeg(const MissionView& view, const std::vector<Eigen::Vector2d>& path,
                std::optional<double> heading_rad);
  std::optional<GraspRequest> closeLook(const MissionView& view) const;
  HeadCommand lookAt(const Pose2& base, const Eigen::Vector3d& block_m) const;
  double coverage(const OccupancyGrid& map) const;
  // One failed attempt: retry in place, or (move_base) from a pose shifted along the front.
  void failAttempt(const MissionView& view, const char* why, std::vector<std::string>& events,
                   bool move_base = false);
  bool driveToRepose(const MissionView& view, std::vector<std::string>& events);
  void stow(const MissionView& view);

  const RobotKnowledge& knowledge_;
  const StackSettings& settings_;
  AutonomyParams params_;
  StorePlan plan_;
  double base_height_m_;
  HeadCommand rest_head_;
  std::vector<SolidBox> solids_;  // the plan's boards, panels, tables and walls (world frame)
  ArmCommand tuck_;
  double stow_start_s_ = 0.0;
  std::optional<Pose2> repose_;  // after the stow: drive here for the next attempt
  BasePlanner planner_;
  ComponentParams explorer_params_;  // exploration.params, the section as settings
  std::unique_ptr<ExplorationStrategy> explorer_;
  RouteFollower follower_;
  BlockTargets targets_;
  ViewCoverage view_;
  int frames_seen_ = 0;
  std::vector<std::uint8_t> reachable_;  // plan free space reachable from the start
  std::size_t reachable_cells_ = 0;
  bool exploring_ = true;
  int safety_stops_ = 0;  // since a leg last ended at its goal
  int recoveries_ = 0;
  double start_s_ = -1.0;
  Phase phase_ = Phase::Decide;
  int target_ = -1;  // block map entry of the current trip, -1 while exploring
  Eigen::Vector3d target_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d target_normal_ = Eigen::Vector2d::Zero();  // its shelf front's outward normal
  double leg_deadline_s_ = 0.0;
  double look_start_s_ = 0.0;
  int closings_before_ = 0;  // gripper closings when the current grasp began
  std::vector<Eigen::Vector2d> goals_;
  std::vector<Eigen::Vector2d> driven_;
};

}  // namespace ab
