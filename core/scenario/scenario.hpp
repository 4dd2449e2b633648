// The immutable scenario: one fully resolved configuration of world, robot, stack and scoring.
// Parsed and validated once, then shared read-only by every worker (MuJoCo's mjModel).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/rng/rng.hpp"
#include "core/scenario/arm_params.hpp"
#include "core/scenario/mapping_params.hpp"
#include "core/scenario/perception_params.hpp"
#include "core/scenario/planner_params.hpp"
#include "core/scenario/robot_params.hpp"
#include "core/scenario/stack_params.hpp"
#include "core/scenario/world.hpp"

namespace ab {

// A robot parameter given in the file as a range ({uniform: [lo, hi]}) instead of a number:
// each episode draws its own value from the ParamDraws stream, in file order.
struct ParamDraw {
  std::string key;  // e.g. "robot.wheels.tau_left_s"
  double lo = 0.0;
  double hi = 0.0;
};

// Seeded randomisation of the world, off by default.
struct Randomization {
  bool blocks = false;       // place the blocks on random shelf slots (both board levels)
  int block_count = 12;
  double start_xy_m = 0.0;   // start position jitter: uniform in ±start_xy_m per axis
  double start_yaw_rad = 0.0;
  std::vector<ParamDraw> params;
};

struct Scenario {
  std::string name;
  std::uint64_t seed = 1;
  int episodes = 8;

  World world;
  RobotParams robot;
  SimParams sim;
  OdometryParams odometry;
  ControlParams control;
  MissionParams mission;
  MappingParams mapping;
  LocalizationParams localization;
  ExplorationParams exploration;
  PlannerParams planner;
  PerceptionParams perception;
  ArmParams arm;
  ScoreParams score;
  Randomization randomize;

  // The swept keys and this configuration's values, as the matrix gave them (CSV columns).
  std::vector<std::pair<std::string, std::string>> swept;
};

// What one episode actually runs with: the scenario's robot with its per-episode draws applied,
// the jittered start pose and the (maybe re-laid) blocks. Made by drawEpisodeSetup().
struct EpisodeSetup {
  std::uint64_t seed = 0;
  RobotParams robot;
  std::vector<Block> blocks;
};

// Applies the scenario's randomisation for one episode; all draws come from `seed`'s streams.
EpisodeSetup drawEpisodeSetup(const Scenario& scenario, std::uint64_t episode_seed);

// A scenario file with its matrix expanded: one Scenario per configuration.
struct ScenarioSet {
  std::string source;   // file path, or "<built-in grocery>"
  std::string digest;   // hex digest of the resolved configurations (manifest, compare, check)
  std::vector<std::string> swept_keys;
  std::vector<Scenario> configs;
};

}  // namespace ab
