// The built-in stack as a RobotProgram ("builtin_stack"): the scenario's mission (a route per
// run, collecting the blocks, or a planner study) driven by RobotStack with the parts the
// registry names, reporting what it believes through the same interface as any program.
#pragma once

#include <memory>

#include "robot/api/robot_program.hpp"
#include "robot/arm/arm_model.hpp"
#include "robot/stack/robot_stack.hpp"

namespace ab {

class BuiltinStackProgram final : public RobotProgram {
 public:
  explicit BuiltinStackProgram(const ProgramContext& context);

  void begin(SensorPort& sensors, const RunStart& run) override;
  void step(SensorPort& sensors, CommandSink& commands) override;
  bool finished() const override { return stack_.routeDone(); }
  void report(StepReport& out) const override { stack_.report(out); }
  void reportBeliefs(BeliefReport& out) const override { stack_.reportBeliefs(out); }

  // The stack itself, for the repository's own measurements of its cost (bench/); the episode
  // reads only the reports.
  const RobotStack& stack() const { return stack_; }

 private:
  // The stack's tuning: the StackSettings in the program's parameters (the episode puts the
  // scenario's there), or the defaults when none were given.
  std::shared_ptr<const StackSettings> settings_;
  ArmModel arm_;  // the robot's own model of its arm (the TIAGo Steel datasheet)
  RobotStack stack_;
};

}  // namespace ab
