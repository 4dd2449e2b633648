// The built-in stack as a RobotProgram ("builtin_stack"): the scenario's mission (a route per
// run, or exploring for blocks) driven by RobotStack with the parts the registry names.
#pragma once

#include "core/arm/arm_model.hpp"
#include "core/robot/robot_program.hpp"
#include "core/stack/robot_stack.hpp"

namespace ab {

class BuiltinStackProgram final : public RobotProgram {
 public:
  explicit BuiltinStackProgram(const ProgramContext& context);

  void begin(SensorPort& sensors, const RunStart& run) override;
  void step(SensorPort& sensors, CommandSink& commands) override;
  bool finished() const override { return stack_.routeDone(); }
  Pose2 odometryPose() const override { return stack_.odometryPose(); }
  Pose2 worldPose() const override { return stack_.worldPose(); }
  int waypointsReached() const override { return stack_.pointsReached(); }
  RobotStack* builtinStack() override { return &stack_; }

 private:
  ArmModel arm_;  // the robot's own model of its arm (the TIAGo Steel datasheet)
  RobotStack stack_;
};

}  // namespace ab
