// The "webots" program's entry in the registry; see webots_component.hpp.
#include "webots/host/webots_component.hpp"

#include <filesystem>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "webots/host/controller_runtime.hpp"
#include "webots/host/webots_program.hpp"

namespace ab::webots {

void addWebotsProgram(ProgramTable& programs) {
  ParamSpec controller{"controller",
                       "",
                       0,
                       0,
                       0,
                       "the Webots controller: NAME.py (run by python3) or an executable"};
  controller.text = true;
  controller.path = true;
  ParamSpec args{"args", "", 0, 0, 0, "the controller's command-line arguments"};
  args.text = true;
  ParamSpec name{"robot_name", "", 0, 0, 0, "the robot's name (getName; default TIAGo Steel)"};
  name.text = true;
  ParamSpec custom{"custom_data", "", 0, 0, 0, "the robot's customData as the controller starts"};
  custom.text = true;
  std::vector<ParamSpec> specs{controller, args, name, custom};
  for (const char* device : {"camera", "display", "lidar", "compass", "gps"}) {
    ParamSpec s{std::string(device) + "_name",
                "",
                0,
                0,
                0,
                std::string("the ") + device + "'s device name (\"\": the TIAGo's; none: no " +
                    device + ")"};
    s.text = true;
    specs.push_back(s);
  }
  specs.push_back({"display_width_px", "px", 360, 1, 4096, "the display's width"});
  specs.push_back({"display_height_px", "px", 360, 1, 4096, "the display's height"});
  specs.push_back({"camera_recognition", "", 1, 0, 1, "the camera has a Recognition node"});
  specs.push_back({"step_wall_limit_s", "s", 60.0, 0.001, 1e9,
                   "wall time the controller may take between two steps before it is killed"});
  programs.add({std::string(kWebotsProgramName),
                "a Webots controller (Python, C or C++) run unchanged, one process per episode, "
                "stepped in lockstep over Webots' controller API",
                specs, [](const ProgramContext& k) -> std::unique_ptr<RobotProgram> {
                  ControllerLaunch launch;
                  launch.file = k.params.text("controller");
                  if (launch.file.empty())
                    throw std::runtime_error("no controller given (program.params.controller)");
                  launch.args = k.params.texts("args");
                  WebotsRunOptions options;
                  options.step_wall_limit_s = k.params.get("step_wall_limit_s");
                  options.log_dir = k.log_dir;
                  options.log_name = k.episode_label;
                  DeviceChoices choices;
                  choices.camera = k.params.text("camera_name");
                  choices.display = k.params.text("display_name");
                  choices.lidar = k.params.text("lidar_name");
                  choices.compass = k.params.text("compass_name");
                  choices.gps = k.params.text("gps_name");
                  choices.display_width_px = static_cast<int>(k.params.get("display_width_px"));
                  choices.display_height_px = static_cast<int>(k.params.get("display_height_px"));
                  choices.camera_recognition = k.params.get("camera_recognition") > 0.5;
                  RobotDevices devices = tiagoDevices(k.knowledge, choices);
                  if (!k.params.text("robot_name").empty())
                    devices.name = k.params.text("robot_name");
                  devices.custom_data = k.params.text("custom_data");
                  return std::make_unique<WebotsProgram>(k.knowledge, std::move(devices),
                                                         withRuntime(launch), options);
                }});
}

std::string webotsControllerLabel(const ComponentParams& params) {
  return "Webots controller '" +
         std::filesystem::path(params.text("controller")).filename().string() + "'";
}

}  // namespace ab::webots
