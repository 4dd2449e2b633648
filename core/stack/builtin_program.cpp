// The built-in stack as a RobotProgram; see builtin_program.hpp.
#include "core/stack/builtin_program.hpp"

namespace ab {

BuiltinStackProgram::BuiltinStackProgram(const ProgramContext& context)
    : knowledge_(context.knowledge),
      arm_(tiagoSteelArm()),
      stack_(context.knowledge, arm_, context.random, context.keep_trace, context.components) {}

void BuiltinStackProgram::begin(SensorPort& sensors, const RunStart& run) {
  const MissionParams& mission = knowledge_.mission;
  switch (mission.strategy) {
    case MissionKind::Autonomous:
      stack_.startAutonomous(sensors);
      return;
    case MissionKind::Square: {
      // UMBmark: the first half of the runs clockwise, the second counter-clockwise.
      const bool clockwise = run.index < run.count / 2;
      stack_.startRoute(sensors, squareRoute(mission.square.side_m, clockwise));
      return;
    }
    default:
      stack_.startRoute(sensors, waypointRoute(mission));
  }
}

void BuiltinStackProgram::step(SensorPort& sensors, CommandSink& commands) {
  const RobotCommand cmd = stack_.step(sensors, commands.events());
  commands.setWheels(cmd.wheels);
  if (cmd.head) commands.setHead(*cmd.head);
  if (cmd.arm) commands.setArm(*cmd.arm);
}

}  // namespace ab
