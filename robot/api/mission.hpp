// The mission interface, a component a user may replace: what an episode asks of the robot —
// how many runs, where each starts, the route each is scored against and the built-in stack
// follows, what the arm holds while driving, what the robot must carry. The built-in missions
// (waypoints, square, autonomous, plan_queries) are registered in Components::missions the way
// a plugin registers its own, and a scenario names one: `mission: {strategy: my_route,
// params: {...}}`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "robot/api/component_params.hpp"
#include "robot/api/controller.hpp"
#include "robot/api/mission_params.hpp"
#include "robot/api/robot_program.hpp"

namespace ab {

// A point of a route in the odometry frame of the run's start (origin = the start pose,
// x forward).
struct RoutePoint {
  Point2 at;
  bool stop = false;  // come to rest here before going on (grasp waypoints, the route's end)
  int action = -1;    // the reference project's waypoint action: 1 grab high, 0 grab low
  // A stop point with a heading (route frame): after arriving, turn on the spot to it before
  // coming to rest (a grasp needs the base square to the shelf). With
  // control.stop_position_tolerance_m > 0 the robot first creeps onto the point as well.
  std::optional<double> heading_rad = std::nullopt;
};

// The arm preset held while the base drives, gripper open.
enum class ArmHold {
  Basket,  // the reference project's basket pose (its grab stops start from it)
  Tuck,    // folded over the base (the autonomous mission drives long legs between shelves)
};

// What the robot is asked to do, for any program to read (the built-in stack does each).
enum class MissionTask {
  FollowRoute,    // drive the mission's route of each run, grasping where a point says so
  CollectBlocks,  // no route: find the blocks (camera, lidar map) and collect them
  // No driving: plan between seeded goals on the store plan (mission.queries) and report the
  // plans. The program finishes at once.
  PlanQueries,
};

// Which column groups the episode fills for the mission; the rest stay empty. Plans are
// scored whenever a program reports them.
struct MissionScores {
  bool trajectory = true;  // sim_time_s, distance_m, collisions, drift, ATE, RPE, cross-track
  bool umbmark = false;    // UMBmark's return-position errors (runs in both directions)
  bool store = true;       // blocks and grasps, detections and the block map, the map, loc_*
};

// How an episode of the mission runs: data the episode and the robot's programs read.
struct MissionProtocol {
  int runs = 1;               // runs per episode (UMBmark: both directions' squares)
  bool back_to_mark = false;  // before each run the robot is put back on the episode's start
  MissionTask task = MissionTask::FollowRoute;
  MissionScores scores;
  // The robot looks through its head camera when it has one (false: a planner study, which
  // senses nothing; the episode then makes no camera).
  bool camera_frames = true;
  ArmHold hold = ArmHold::Basket;
  // What the scenario must enable for it, checked when the scenario is loaded.
  bool needs_camera = false;
  bool needs_lidar_map = false;
  bool needs_ik_arm = false;
};

class Mission {
 public:
  virtual ~Mission() = default;
  virtual MissionProtocol protocol() const = 0;
  // Run `run`'s route in the odometry frame of its start: what the built-in stack follows and
  // what the cross-track error is scored against (empty when the robot chooses its way).
  virtual std::vector<RoutePoint> route(const RunStart& run) const = 0;
  // A line for the episode's trace at the start of the run (empty: none).
  virtual std::string runLabel(const RunStart& /*run*/) const { return {}; }
};

// What a mission is made from: the mission section (the built-ins' typed settings: waypoints,
// square, autonomous, queries) and the mission's own parameters (mission.params).
struct MissionContext {
  const MissionParams& mission;
  const ComponentParams& params;
};

}  // namespace ab
