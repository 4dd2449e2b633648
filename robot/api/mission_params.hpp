// The mission section (mission.*) as the robot is told it: which registered mission, its own
// parameters and the built-in missions' typed settings (the waypoint route, the square, the
// autonomous mission's, a planner study's). Part of RobotKnowledge: what the robot is asked to do.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "robot/api/component_params.hpp"

namespace ab {

// Waypoint actions from the seed: -1 turn only, 1 grab the high block, 0 grab the low block.
struct Waypoint {
  double x_m = 0.0;  // odometry frame: origin = start pose, x forward
  double y_m = 0.0;
  int action = -1;
  // Optional 4th element: the heading to turn to on arrival (odometry frame, rad). A waypoint
  // with a heading is a stop even when its action is -1.
  std::optional<double> heading_rad;
};

struct SquareParams {
  double side_m = 4.0;
  int runs_per_direction = 5;
};

// The autonomous mission (robot/stack/autonomous_mission.hpp): explore, map blocks, collect them.
struct AutonomyParams {
  // Pre-grasp pose: the base faces along the shelf front with the shelf on its left (where the
  // arm reaches, as at the reference project's grab stops), its centre front_clearance_m from the
  // front and the block block_ahead_m ahead of it.
  double front_clearance_m = 0.45;
  double block_ahead_m = 0.5;
  // A leg to a pre-grasp pose ends along the shelf front: it is planned to an approach point
  // approach_m behind the pose on the front's line, and its last segment runs parallel to the
  // front onto the pose in the pose's heading instead of pointing into the shelf (0 = plan
  // straight to the pose).
  double approach_m = 0.6;
  int attempts_per_block = 3;    // grasp attempts before a block is given up
  int min_sightings = 2;         // a mapped block is a target after this many sightings
  double view_range_m = 2.5;     // a shelf front counts as seen by the camera within this
  double leg_speed_m_s = 0.2;    // a drive leg is abandoned after path length / this + 30 s
  double look_settle_s = 0.6;    // at the pre-grasp pose: wait this long before the close look
  double look_timeout_s = 4.0;   // no sighting of the block by then: the attempt fails
  double explore_first_s = 0.0;  // explore at least this long before collecting blocks
};

// Planner-only studies (mission.strategy: plan_queries, robot/stack/plan_queries.hpp): seeded
// goals on the store plan's configuration space, each planned from the one before; no driving.
struct QueryParams {
  int count = 20;               // plan queries per episode
  double min_distance_m = 3.0;  // each goal at least this far (straight line) from its start
};

// The mission section. `strategy` names a registered mission (robot/api/mission.hpp;
// checked when the scenario is loaded) and `params` are its own parameters; the rest are the
// built-in missions' settings.
struct MissionParams {
  std::string strategy = "waypoints";
  ComponentParams params;
  std::vector<Waypoint> waypoints;
  SquareParams square;
  AutonomyParams autonomous;
  QueryParams queries;
};

}  // namespace ab
