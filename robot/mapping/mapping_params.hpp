// The built-in stack's mapping, localisation and exploration settings (mapping.*,
// localization.*, exploration.*; part of StackSettings): which methods run and their constants
// (robot/mapping implements them).
#pragma once

#include <string>

#include "robot/api/component_params.hpp"

namespace ab {

enum class LocalizationMap { Known, Built };  // MCL's likelihood field: true map or built map

// The reference project's rule: every lidar hit adds `increment` to its cell, capped at `cap`;
// a cell is an obstacle above `threshold`. No free-space update.
struct HitCountRuleParams {
  double increment = 0.003;
  double cap = 1.0;
  double threshold = 0.6;
};

// Log-odds with ray-traced free space (Thrun, Burgard, Fox, Probabilistic Robotics ch. 9):
// hit cell += occ, every cell the beam crosses before it += free, clamped to [min, max] so the
// map can still change; a cell is an obstacle when its log-odds exceed `threshold`.
struct LogOddsParams {
  double occ = 0.85;   // log(0.7/0.3): P(occupied | hit) = 0.7
  double free = -0.4;  // log(0.4/0.6): P(occupied | beam passed) = 0.4
  double min = -2.0;   // P = 0.12
  double max = 3.5;    // P = 0.97
  double threshold = 0.0;
};

struct MappingParams {
  // Build the occupancy grid from lidar while driving and score it (map_* columns). Missions
  // that plan on the built map need it; the reference project's waypoint run does not, so it is off
  // there.
  bool enabled = false;
  std::string rule = "logodds";  // a rule of the occupancy grid's table (mapRules, robot/mapping)
  double resolution_m = 0.05;
  // A sweep is added only after the believed pose has moved this far or turned this much since
  // the last sweep added (gmapping's linearUpdate / angularUpdate; 0 and 0 = every sweep). At
  // rest, or creeping, the sweeps repeat what the map already holds, and adding a sweep was the
  // autonomous mission's largest cost (667 beams of ~100 cells each at 10 Hz): 0.1 m / 0.1 rad
  // cut its CPU time by 38 % over 20 seeds at the same coverage (0.990); accuracy stays set by
  // whether an episode collides (0.990 median over 50 seeds once collisions were fixed).
  double update_min_d_m = 0.1;
  double update_min_a_rad = 0.1;
  HitCountRuleParams hit_count;
  LogOddsParams logodds;
};

// Monte Carlo localisation in the manner of ROS amcl: odometry motion model (alpha1..alpha4),
// likelihood-field beam model, low-variance resampling when N_eff falls.
struct LocalizationParams {
  // The registered localiser ("odometry", "mcl", a plugin's) and its own parameters
  // (localization.params); the settings below are mcl's.
  std::string method = "odometry";
  ComponentParams params;
  LocalizationMap map = LocalizationMap::Known;
  int particles = 500;
  // Motion noise: per filter step a heading error of variance alpha1 turn^2 + alpha2 trans^2 and
  // a distance error of variance alpha3 trans^2 + alpha4 turn^2 (robot/mapping/motion_model.hpp).
  // amcl's defaults (0.2 each) are sized for real wheels that slip; this robot's encoders are
  // exact, and what its odometry gets wrong (a wheel diameter or track error of a few percent)
  // is far smaller. Much more noise than the odometry's real error is not harmless: along an
  // aisle longer than the lidar's range nothing fixes the position along the aisle, and there
  // the belief random-walks with every resampling by an amount set by this noise (with amcl's
  // values it wandered up to 0.5 m on the reference project's route while odometry stayed within 6
  // mm). Raise them for odometry that errs more, e.g. odometry.source: commands.
  double alpha1 = 0.005;   // heading from turning: std 7 % of the turn
  double alpha2 = 0.001;   // heading from driving: std 0.032 * step length (rad per m)
  double alpha3 = 0.0001;  // distance from driving: std 1 % of the step
  double alpha4 = 1e-5;    // distance from turning: std 3 mm per rad
  // Spread of the initial particles about the believed start, on the known map only: the built
  // map is drawn in the believed start's frame, where that pose is exact by definition.
  double init_std_xy_m = 0.05;
  double init_std_yaw_rad = 0.02;
  int beams = 60;            // beams scored per update, evenly spread over the usable ones
  double sigma_hit_m = 0.1;  // likelihood field's Gaussian
  double z_hit = 0.95;
  double z_rand = 0.05;
  double max_dist_m = 2.0;           // distance field clamp
  double update_min_d_m = 0.1;       // filter update after this much travel...
  double update_min_a_rad = 0.1;     // ...or this much turning (amcl's update_min_d / _a)
  double resample_neff_ratio = 0.5;  // resample when N_eff < ratio * particles
  // Recovery (amcl's recovery_alpha_slow / _fast; 0 turns it off): slow and fast averages of how
  // well the sweeps fit; while the fast one is below the slow one, that share of the resampled
  // particles is drawn afresh about the estimate with this spread.
  double recovery_alpha_slow = 0.001;
  double recovery_alpha_fast = 0.1;
  double recovery_std_xy_m = 0.2;
  double recovery_std_yaw_rad = 0.1;
  // Built map: rebuild the likelihood field from the grid every this many updates (sweeps).
  int map_refresh_updates = 10;
};

struct ExplorationParams {
  // The registered exploration strategy and its own parameters (exploration.params).
  std::string strategy = "nearest_frontier";
  ComponentParams params;
  double coverage_goal = 0.95;       // stop exploring when this share of free space is observed
  double budget_s = 600.0;           // or when this much simulated time has passed
  double inflation_radius_m = 0.35;  // footprint radius + margin for frontier reachability
  int min_frontier_cells = 8;        // smaller frontier clusters are sensor noise
  double gain_radius_m = 3.0;        // information gain: unknown cells within this of the goal
  double min_goal_distance_m = 0.5;  // goals nearer than this to the robot are skipped
};

}  // namespace ab
