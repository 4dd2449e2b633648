// The "webots" program's entry in the registry; see webots_component.hpp.
#include "core/webots/host/webots_component.hpp"

#include <memory>
#include <stdexcept>

#include "core/webots/host/controller_runtime.hpp"
#include "core/webots/host/webots_program.hpp"

namespace ab::webots {

void addWebotsProgram(ProgramTable& programs) {
  ParamSpec controller{"controller", "", 0, 0, 0,
                       "the Webots controller: NAME.py (run by python3) or an executable"};
  controller.text = true;
  controller.path = true;
  ParamSpec args{"args", "", 0, 0, 0, "the controller's command-line arguments"};
  args.text = true;
  ParamSpec name{"robot_name", "", 0, 0, 0, "the robot's name (getName; default TIAGo Steel)"};
  name.text = true;
  ParamSpec custom{"custom_data", "", 0, 0, 0, "the robot's customData as the controller starts"};
  custom.text = true;
  programs.add(
      {"webots",
       "a Webots controller (Python, C or C++) run unchanged, one process per episode, "
       "stepped in lockstep over Webots' controller API",
       {controller, args, name, custom,
        {"step_wall_limit_s", "s", 60.0, 0.001, 1e9,
         "wall time the controller may take between two steps before it is killed"}},
       [](const ProgramContext& k) -> std::unique_ptr<RobotProgram> {
         ControllerLaunch launch;
         launch.file = k.params.text("controller");
         if (launch.file.empty())
           throw std::runtime_error("no controller given (program.params.controller)");
         launch.args = k.params.texts("args");
         WebotsRunOptions options;
         options.step_wall_limit_s = k.params.get("step_wall_limit_s");
         options.log_dir = k.log_dir;
         options.log_name = k.episode_label;
         RobotDevices devices = tiagoDevices(k.knowledge);
         if (!k.params.text("robot_name").empty()) devices.name = k.params.text("robot_name");
         devices.custom_data = k.params.text("custom_data");
         return std::make_unique<WebotsProgram>(k.knowledge, std::move(devices),
                                                withRuntime(launch), options);
       }});
}

}  // namespace ab::webots
