// The built-in stack's driving settings (control.*): which registered controller, its own
// parameters, the built-in controllers' and the route follower's constants and the lidar safety
// layer. Handed to the controller the stack makes as its settings (ComponentParams::settings);
// none of these change the simulated world.
#pragma once

#include <string>

#include "robot/api/component_params.hpp"

namespace ab {

// The autonomous mission's lidar safety layer (robot/stack/safety_layer.hpp). It checks the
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
  // The registered controller (robot/api/components.hpp) and its own parameters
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

}  // namespace ab
