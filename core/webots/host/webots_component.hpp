// Registers the robot program "webots": `program: {name: webots, params: {controller: FILE,
// args: [...]}}`, or `aislebench run --controller FILE`.
#pragma once

#include "core/robot/components.hpp"

namespace ab::webots {

void addWebotsProgram(ProgramTable& programs);

}  // namespace ab::webots
