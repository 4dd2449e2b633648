// The built-in stack as a RobotProgram; see builtin_program.hpp.
#include "core/stack/builtin_program.hpp"

namespace ab {

BuiltinStackProgram::BuiltinStackProgram(const ProgramContext& context)
    : arm_(tiagoSteelArm()),
      stack_(context.knowledge, arm_, context.random, context.keep_trace, context.components) {}

void BuiltinStackProgram::begin(SensorPort& sensors, const RunStart& run) {
  stack_.begin(sensors, run);
}

void BuiltinStackProgram::step(SensorPort& sensors, CommandSink& commands) {
  const RobotCommand cmd = stack_.step(sensors, commands.events());
  commands.setWheels(cmd.wheels);
  if (cmd.head) commands.setHead(*cmd.head);
  if (cmd.arm) commands.setArm(*cmd.arm);
}

}  // namespace ab
