// An imported Webots world as a scenario file: the world: section, the robot's start pose, its
// camera's and lidar's numbers (robot.sensors; the built-in TIAGo's stay for a device the robot
// lacks) and comments listing its devices and what was skipped or left out (unknown node types,
// unreachable targets).
#pragma once

#include <string>

#include "webots/importer/webots_import.hpp"

namespace ab {

// YAML text that loadScenarioText accepts. `world_name` becomes the scenario's name; `source`
// is named in the header comment. Numbers are printed with up to 6 decimals (micrometres).
std::string webotsScenarioYaml(const WebotsImport& imported, const std::string& world_name,
                               const std::string& source);

}  // namespace ab
