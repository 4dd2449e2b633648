// The immutable scenario: one fully resolved configuration of world, robot, stack and scoring.
// Parsed and validated once, then shared read-only by every worker (MuJoCo's mjModel).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "robot/api/components.hpp"
#include "robot/rng/rng.hpp"
#include "sim/scenario/arm_physics_params.hpp"
#include "sim/scenario/robot_params.hpp"
#include "sim/scenario/world.hpp"
#include "robot/stack/stack_settings.hpp"  // the built-in stack's sections (header-only types)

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
  bool blocks = false;  // place the blocks on random shelf slots (both board levels)
  int block_count = 12;
  double start_xy_m = 0.0;  // start position jitter: uniform in ±start_xy_m per axis
  double start_yaw_rad = 0.0;
  std::vector<ParamDraw> params;
};

// The integrator of the wheel motors and torso sway (both SUNDIALS): ARKODE's explicit third-order
// Runge-Kutta pair (ERKStep, Bogacki-Shampine 3(2)), or CVODE's variable-order Adams method.
enum class DriveIntegrator { ArkodeErk3, CvodeAdams };

struct SimParams {
  double physics_step_s = 0.016;
  double control_step_s = 0.032;  // must be a whole multiple of physics_step_s
  double max_time_s = 900.0;      // the watchdog: an episode ends here whatever it is doing
  DriveIntegrator drive_integrator = DriveIntegrator::ArkodeErk3;
};

struct ScoreParams {
  // RPE segment lengths along the true path. KITTI uses 100..800 m; a store episode drives tens
  // of metres, so the default is the same eight lengths at 1/100 scale.
  std::vector<double> rpe_segment_lengths_m{1, 2, 3, 4, 5, 6, 7, 8};
  int rpe_start_stride = 10;  // KITTI starts a segment at every 10th pose
};

struct Scenario {
  std::string name;
  std::uint64_t seed = 1;
  int episodes = 8;

  World world;
  ProgramSettings program;  // the robot software that runs (a registered RobotProgram)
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
  ArmPhysicsParams arm_physics;  // arm.physics.*: the simulated world's arm rules
  ScoreParams score;
  Randomization randomize;

  // The registry the scenario's component names were checked against and its parts are made
  // from: the built-ins unless plugins were loaded (LoadOptions::components).
  const Components* components = &builtinComponents();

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
  std::string source;  // file path, or "<built-in grocery>"
  std::string digest;  // hex digest of the resolved configurations (manifest, compare, check)
  std::vector<std::string> swept_keys;
  std::vector<Scenario> configs;
};

}  // namespace ab
