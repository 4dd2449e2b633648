// `aislebench run` with a Webots controller: `--controller FILE [--controller-args ...]` on any
// scenario, or a Webots project's world (`run PROJECT/worlds/NAME.wbt`), imported as
// import-webots does, driven by the controller its robot node names.
#pragma once

#include <string>
#include <vector>

#include "sim/scenario/load.hpp"

namespace ab::cli {

// The overrides that make the scenario's program the Webots controller `file` (made absolute:
// episodes may run in other processes) with `args`, its lidar and camera sampled at the periods
// the controller enables them with. Throws InputError when the file is missing.
std::vector<Override> controllerOverrides(const std::string& file,
                                          const std::vector<std::string>& args);

// A Webots world to run: its scenario text and the controller the robot node names, found as
// Webots finds it (PROJECT/controllers/NAME/NAME.py, or an executable NAME there).
struct WorldRun {
  std::string yaml;
  std::string controller;       // absolute path
  std::vector<Override> robot;  // the robot node's name and customData for the program
};

bool isWebotsWorld(const std::string& path);
// Throws InputError (file, line, field) when the world has no robot, names no controller, the
// robot is a supervisor, or the controller is not in the project.
WorldRun prepareWorldRun(const std::string& world_path);

}  // namespace ab::cli
