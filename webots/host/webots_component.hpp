// Registers the robot program "webots": `program: {name: webots, params: {controller: FILE,
// args: [...]}}`, or `aislebench run --controller FILE`.
#pragma once

#include <string>
#include <string_view>

#include "robot/api/components.hpp"

namespace ab::webots {

inline constexpr std::string_view kWebotsProgramName = "webots";

void addWebotsProgram(ProgramTable& programs);

// "Webots controller 'NAME.py'": the user code an episode of the program runs (its file name),
// as breadcrumbs and error rows name it.
std::string webotsControllerLabel(const ComponentParams& params);

}  // namespace ab::webots
