// Parameters of the robot's software: what it believes about the robot (nominal kinematics)
// and how it drives. None of these change the simulated world.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/robot/component_params.hpp"

namespace ab {

// commands = the reference project's first, drifting version
enum class OdometrySource { Encoders, Commands };
enum class HeadingSource { Encoders, Compass };

struct OdometryParams {
  OdometrySource source = OdometrySource::Encoders;
  HeadingSource heading = HeadingSource::Encoders;
  // Believed; the reference project's MAX_SPEED_MS / MAX_SPEED = 0.0904.
  double wheel_radius_m = 0.0985;
  double track_m = 0.4044;  // believed AXLE_LENGTH
  double left_gain = 1.0;   // per-wheel distance corrections (UMBmark c_L, c_R)
  double right_gain = 1.0;
};

// The autonomous mission's lidar safety layer (core/stack/safety_layer.hpp). It checks the
// round footprint against the returns of the newest sweep and of the last memory_s (within
// memory_range_m; the sector behind the base is blind to the lidar), along the motions both the
// commanded and the measured wheel speeds make, straight or on an arc, forward or back
// (returns whose bearing from the base is within sector_half_angle_rad count). Towards a return
// the speed is capped at (gap - margin_m) / reaction_s; travel faster than that which the
// command does not stop (a lagging wheel's run-on, its travel while the base turns on the
// spot) is braked: both wheels commanded against it, brake_gain times the excess. Driving on
// inside margin_m of a return the base stops, after stop_s reverses at backoff_speed_rad_s
// until backoff_m are driven (or backoff_timeout_s, or a remembered return behind comes
// within the margin), comes to rest and the mission plans again from there; the
// stops_per_leg-th stop before a leg reaches its goal abandons the leg (its block counts a
// failed attempt). reaction_s covers the braked run-on; the memory keeps returns in place
// between sweeps, so the sweep interval needs no allowance.
struct SafetyParams {
  bool enabled = true;
  double margin_m = 0.06;
  double reaction_s = 0.6;
  double sector_half_angle_rad = 3.14159;
  double stop_s = 0.5;
  double backoff_m = 0.15;
  double backoff_speed_rad_s = 1.0;
  double backoff_timeout_s = 4.0;
  int stops_per_leg = 2;
  double memory_s = 3.0;
  double memory_range_m = 1.2;
  double brake_gain = 2.0;
};

struct ControlParams {
  // The registered controller (core/robot/components.hpp) and its own parameters
  // (control.params), resolved against its schema when the scenario is loaded.
  std::string controller = "bearing";
  ComponentParams params;
  bool velocity_matching = false;         // the reference project's wheel-speed matching fix
  double matching_tolerance_rad_s = 0.1;  // the reference project's TOLERANCE (its code)
  double matching_offset_rad_s = 0.1;     // the reference project's "+ 0.1"
  double drive_speed_rad_s = 5.0;         // wheel speed when driving straight
  double turn_speed_rad_s = 2.0;          // wheel speed magnitude when turning on the spot
  double bearing_tolerance_rad = 0.05;    // the reference project's turn-then-drive threshold
  double bearing_retry_rad = 0.3;         // while driving, turn on the spot again above this
  double goal_tolerance_m = 0.05;         // a waypoint counts as reached within this
  double lookahead_m = 0.4;               // pure pursuit
  double heading_kp = 3.0;      // pure pursuit: turn rate per rad of heading error on the spot
  double max_accel_m_s2 = 0.4;  // the better controller's speed ramp
  // Pure pursuit near shelves: from rest it turns on the spot first while the look-ahead point
  // is more than align_first_rad off the heading (else only above 0.8 rad), and it ramps its
  // speed down to pass-through points where the route turns by more than corner_slow_rad, as
  // to a stop (the turn there is on the spot; arriving at speed would carry the base past).
  // A stop's ramp plans with half of max_accel_m_s2, which a lagging wheel can follow.
  double align_first_rad = 0.3;
  double corner_slow_rad = 0.8;
  // Stops with a heading (grasp poses), for either controller: after coming to rest, creep onto
  // the point while it is farther than stop_position_tolerance_m (0 = stay where the controller
  // stopped), then turn on the spot to the heading until within stop_heading_tolerance_rad.
  // Both moves are proportional (gains in 1/s: yaw rate per rad, speed per m left) and slow
  // next to the wheels' lag, between stop_min_speed_rad_s and turn_speed_rad_s /
  // creep_speed_rad_s of wheel speed.
  double stop_position_tolerance_m = 0.0;
  double stop_heading_tolerance_rad = 0.003;
  double stop_turn_gain = 0.7;
  double creep_gain = 1.0;
  double creep_speed_rad_s = 1.0;
  double stop_min_speed_rad_s = 0.02;
  SafetyParams safety;
};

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

// The autonomous mission (core/stack/autonomous_mission.hpp): explore, map blocks, collect them.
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

// Planner-only studies (mission.strategy: plan_queries, core/stack/plan_queries.hpp): seeded
// goals on the store plan's configuration space, each planned from the one before; no driving.
struct QueryParams {
  int count = 20;               // plan queries per episode
  double min_distance_m = 3.0;  // each goal at least this far (straight line) from its start
};

// The mission section. `strategy` names a registered mission (core/robot/mission.hpp;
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
