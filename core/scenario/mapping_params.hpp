// The robot's mapping, localisation and exploration software (mapping.*, localization.*,
// exploration.*): which methods run and their constants (core/mapping implements them).
#pragma once

namespace ab {

enum class MapSource { Lidar, GroundTruth };
enum class MapRule { Seed, LogOdds };
enum class LocalizationMethod { Odometry, Mcl };
enum class LocalizationMap { Known, Built };  // MCL's likelihood field: true map or built map
enum class ExplorationKind { NearestFrontier, InformationGain, RrtWander };

// The seed's rule (facts.md): every lidar hit adds `increment` to its cell, capped at `cap`;
// a cell is an obstacle above `threshold`. No free-space update.
struct SeedRuleParams {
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
  // that plan on the built map need it; the seed's waypoint run does not, so it is off there.
  bool enabled = false;
  MapSource source = MapSource::Lidar;
  MapRule rule = MapRule::LogOdds;
  double resolution_m = 0.05;
  SeedRuleParams seed;
  LogOddsParams logodds;
};

// Monte Carlo localisation in the manner of ROS amcl: odometry motion model (alpha1..alpha4),
// likelihood-field beam model, low-variance resampling when N_eff falls.
struct LocalizationParams {
  LocalizationMethod method = LocalizationMethod::Odometry;
  LocalizationMap map = LocalizationMap::Known;
  int particles = 500;
  double alpha1 = 0.2;  // rotation noise from rotation
  double alpha2 = 0.2;  // rotation noise from translation
  // amcl's defaults are 0.2 for all four. The translation terms are lower here: along a 15 m
  // aisle the lidar cannot see the aisle's ends, so nothing corrects a random walk in x, and
  // that walk's variance (alpha3 * distance * update step) grows with every filter run.
  double alpha3 = 0.02;         // translation noise from translation
  double alpha4 = 0.05;         // translation noise from rotation
  double init_std_xy_m = 0.05;  // spread of the initial particles about the believed start
  double init_std_yaw_rad = 0.02;
  int beams = 60;            // beams used per update (evenly subsampled)
  double sigma_hit_m = 0.1;  // likelihood field's Gaussian
  double z_hit = 0.95;
  double z_rand = 0.05;
  double max_dist_m = 2.0;           // distance field clamp
  double update_min_d_m = 0.1;       // filter update after this much travel...
  double update_min_a_rad = 0.1;     // ...or this much turning (amcl's update_min_d / _a)
  double resample_neff_ratio = 0.5;  // resample when N_eff < ratio * particles
  int map_refresh_updates = 10;  // built map: rebuild the likelihood field every this many updates
};

struct ExplorationParams {
  ExplorationKind strategy = ExplorationKind::NearestFrontier;
  double coverage_goal = 0.95;       // stop exploring when this share of free space is observed
  double budget_s = 600.0;           // or when this much simulated time has passed
  double inflation_radius_m = 0.35;  // footprint radius + margin for frontier reachability
  int min_frontier_cells = 8;        // smaller frontier clusters are sensor noise
  double gain_radius_m = 3.0;        // information gain: unknown cells within this of the goal
  double min_goal_distance_m = 0.5;  // goals nearer than this to the robot are skipped
};

}  // namespace ab
