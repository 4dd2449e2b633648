// The whole robot software as one component: a RobotProgram is stepped once per control step
// with the robot's sensors and a command sink, as a Webots controller's main loop is. The
// built-in stack is one program ("builtin_stack"); a user brings another by registering it
// (robot/api/plugin_api.hpp, or Components::programs in a program that runs batches) and
// naming it in a scenario: `program: {name: my_program, params: {gain: 2}}`.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "robot/api/commands.hpp"
#include "robot/api/component_params.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/api/robot_report.hpp"
#include "robot/api/sensor_port.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/rng/random_streams.hpp"

namespace ab {

struct Components;

// Which program a scenario runs, and its own parameters (program.params), resolved against the
// program's schema when the scenario is loaded.
struct ProgramSettings {
  std::string name = "builtin_stack";
  ComponentParams params;
  // Where a program that runs other processes keeps their logs (`run --keep-logs DIR`; "":
  // nowhere). A run option, not part of the scenario (nor of its digest).
  std::string log_dir;
};

// Where the program's commands go. Wheel speeds hold until set again (Webots' setVelocity);
// a head or arm target holds until the next one. Events are free text for the episode's trace.
class CommandSink {
 public:
  void setWheels(const WheelCommand& wheels) { command_.wheels = wheels; }
  void setHead(const HeadCommand& head) { command_.head = head; }
  void setArm(const ArmCommand& arm) { command_.arm = arm; }
  void log(std::string event) { events_.push_back(std::move(event)); }

  // The simulator's side: this step's commands (the head and arm targets are handed on once).
  RobotCommand take() {
    RobotCommand c = command_;
    command_.head.reset();
    command_.arm.reset();
    return c;
  }
  std::vector<std::string>& events() { return events_; }

 private:
  RobotCommand command_;
  std::vector<std::string> events_;
};

// One run of the mission: UMBmark's squares are 2n runs, each from the same mark with the
// robot put back on it; every other mission is one run.
struct RunStart {
  int index = 0;
  int count = 1;
};

class RobotProgram {
 public:
  virtual ~RobotProgram() = default;
  // A run begins with the robot at rest where it starts; its odometry frame starts here.
  virtual void begin(SensorPort& sensors, const RunStart& run) = 0;
  // One control step: read what it needs from `sensors`, send commands to `commands`.
  virtual void step(SensorPort& sensors, CommandSink& commands) = 0;
  // The run is over: the episode ends it (or starts the next run).
  virtual bool finished() const = 0;

  // What the program believes, scored against the truth (robot/api/robot_report.hpp): the
  // episode asks for a StepReport after every step and a BeliefReport when a run ends. An item
  // left empty is not scored (its columns stay empty).
  virtual void report(StepReport& out) const { (void)out; }
  virtual void reportBeliefs(BeliefReport& out) const { (void)out; }

  // Non-empty: the program gives up with this message. The episode stops after the step (or
  // begin) it is first seen in and scores the row as far as it got, with status=error and
  // "robot program '<name>': <message>" as the row's message.
  virtual std::string failure() const { return {}; }
};

// What a program is made from: all the robot may know, its own parameters, the registry (to
// reuse built-in parts by name), its random numbers (only from these streams) and whether the
// episode keeps a trace (plans and the like may then be kept for it). The episode adds the
// built-in stack's tuning to the parameters as settings (robot/stack/stack_settings.hpp): the
// built-in program reads them, and a program that makes the built-in program or its parts hands
// them on (ComponentParams::settingsOnly).
struct ProgramContext {
  const RobotKnowledge& knowledge;
  const ComponentParams& params;
  const Components& components;
  const RandomStreams& random;
  bool keep_trace = false;
  std::string log_dir;        // ProgramSettings::log_dir
  std::string episode_label;  // "c<config>_e<episode>": names the episode's log files
};

}  // namespace ab
