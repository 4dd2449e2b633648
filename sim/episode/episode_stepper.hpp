// One episode stepped from outside, control step by control step (aislebench.Env, a learning
// loop): the episode runs as any other (runEpisode, on a thread of its own) with an agent in
// the scenario's robot program slot. At each control step the agent hands out what the robot
// senses plus the truth counters a reward needs, and waits for the wheel command to apply; when
// the episode ends its row is kept. The episode code itself is unchanged: the batch's rows and
// an Env's are made by the same loop.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "robot/api/commands.hpp"
#include "robot/api/components.hpp"
#include "robot/api/controller.hpp"
#include "robot/api/readings.hpp"
#include "sim/episode/episode_row.hpp"
#include "sim/scenario/scenario.hpp"

namespace ab {

// The name the agent is registered under: as the whole robot program (program.name), or as the
// built-in stack's controller (control.controller), when the stack keeps its mission, planner
// and arm and the agent only drives.
inline constexpr const char* kAgentProgram = "env_agent";

struct AgentObservation {
  double t_s = 0.0;
  // As the controller: the controller's input (pose belief, route segment, measured wheel
  // speeds); the sensor fields below stay empty then, and the truth counters 0.
  std::optional<ControlInput> control;
  bool new_segment = false;  // the route moved on to a new segment since the last step
  EncoderReading encoders;
  CompassReading compass;
  std::vector<double> lidar_ranges_m;  // the newest complete sweep (empty before the first)
  Pose2 odometry;                      // the agent's dead reckoning from the encoders
  // Truth, for the reward only (the robot's software never sees it): blocks in the basket,
  // base collisions so far.
  int blocks_in_basket = 0;
  int collisions = 0;
};

class EpisodeStepper {
 public:
  // Registers the agent (kAgentProgram) as a program and as a controller in `components`;
  // scenarios loaded against them that name it are stepped by this stepper. One per registry.
  explicit EpisodeStepper(Components& components);
  ~EpisodeStepper();  // ends a running episode (its row is dropped)
  EpisodeStepper(const EpisodeStepper&) = delete;
  EpisodeStepper& operator=(const EpisodeStepper&) = delete;

  // Starts episode `episode` of configuration `config` (ending a running one) and waits for its
  // first observation. The row is the batch's row of that (config, episode) for this agent.
  // False when the episode ended before its first control step (row() says why).
  bool reset(const ScenarioSet& set, int config, int episode);
  // Applies `wheels` for the current control step, runs the physics until the next one and waits
  // for its observation. False when the episode ended instead (row() holds its row).
  bool step(const WheelCommand& wheels);

  const AgentObservation& observation() const { return observation_; }
  const std::optional<EpisodeRow>& row() const { return row_; }

  struct Channel;  // shared with the agent program on the episode's thread

 private:
  void finish();
  bool waitForEpisode();

  std::shared_ptr<Channel> channel_;
  std::thread episode_;
  AgentObservation observation_;
  std::optional<EpisodeRow> row_;
};

}  // namespace ab
