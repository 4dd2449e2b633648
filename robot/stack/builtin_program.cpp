// The built-in stack as a RobotProgram; see builtin_program.hpp.
#include "robot/stack/builtin_program.hpp"

namespace ab {

namespace {

std::shared_ptr<const StackSettings> settingsOf(const ComponentParams& params) {
  std::shared_ptr<const StackSettings> s = params.sharedSettings<StackSettings>();
  return s ? s : std::make_shared<const StackSettings>();
}

}  // namespace

BuiltinStackProgram::BuiltinStackProgram(const ProgramContext& context)
    : settings_(settingsOf(context.params)),
      arm_(tiagoSteelArm()),
      stack_(context.knowledge, *settings_, arm_, context.random, context.keep_trace,
             context.components) {}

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
