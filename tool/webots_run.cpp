// Running Webots controllers and worlds; see webots_run.hpp.
#include "tool/webots_run.hpp"

#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "batch/results/file_io.hpp"
#include "robot/api/input_error.hpp"
#include "webots/importer/webots_import.hpp"
#include "webots/importer/webots_yaml.hpp"

namespace ab::cli {
namespace fs = std::filesystem;

std::vector<Override> controllerOverrides(const std::string& file,
                                          const std::vector<std::string>& args) {
  std::error_code ec;
  const fs::path path = fs::absolute(file, ec);
  if (ec || !fs::is_regular_file(path))
    throw InputError("--controller", 0, file, "no such controller file");
  // JSON text is YAML: the values reach the scenario as a string and a list of strings.
  std::vector<Override> out{{"program.name", "webots"},
                            {"program.params.controller", nlohmann::json(path.string()).dump()}};
  // Webots renders a lidar and a camera at the period they are enabled with: no rate of the
  // robot's own caps them (a --set after this may still).
  out.push_back({"robot.sensors.lidar.rate_hz", "1000"});
  out.push_back({"robot.sensors.camera.rate_hz", "1000"});
  if (!args.empty()) out.push_back({"program.params.args", nlohmann::json(args).dump()});
  return out;
}

bool isWebotsWorld(const std::string& path) { return fs::path(path).extension() == ".wbt"; }

WorldRun prepareWorldRun(const std::string& world_path) {
  const std::string text = readTextFile(world_path);
  const WebotsImport imported = importWebotsWorld(text, world_path);
  if (!imported.has_robot)
    throw InputError(world_path, 0, "Robot", "the world has no robot to run a controller on");
  const int line = imported.robot_line;
  if (imported.robot_supervisor)
    throw InputError(world_path, line, "supervisor",
                     "the robot is a Supervisor: the robot's software may not read the "
                     "simulator's truth");
  const std::string& name = imported.robot_controller;
  if (name.empty() || name == "<none>" || name == "<generic>" || name == "<extern>")
    throw InputError(world_path, line, "controller",
                     "the robot names no controller to run (controller \"" + name + "\")");
  // PROJECT/worlds/NAME.wbt -> PROJECT/controllers/<controller>/
  const fs::path folder =
      fs::absolute(world_path).parent_path().parent_path() / "controllers" / name;
  WorldRun run;
  for (const fs::path& candidate : {folder / (name + ".py"), folder / name})
    if (fs::is_regular_file(candidate) &&
        (candidate.extension() == ".py" || access(candidate.c_str(), X_OK) == 0)) {
      run.controller = candidate.string();
      break;
    }
  if (run.controller.empty())
    throw InputError(world_path, line, "controller",
                     "controller '" + name + "' not found: expected " + (folder / name).string() +
                         ".py or an executable " + (folder / name).string());
  run.yaml = webotsScenarioYaml(imported, fs::path(world_path).stem().string(), world_path);
  if (!imported.robot_name.empty())
    run.robot.push_back({"program.params.robot_name", nlohmann::json(imported.robot_name).dump()});
  run.robot.push_back(
      {"program.params.custom_data", nlohmann::json(imported.robot_custom_data).dump()});
  // The devices as the robot node names them; one it does not carry is absent.
  const WebotsRobotDevices& d = imported.robot_devices;
  const auto device = [&run](const char* key, const std::optional<std::string>& name) {
    run.robot.push_back({std::string("program.params.") + key + "_name",
                         nlohmann::json(name.value_or("none")).dump()});
  };
  const auto nameOf = [](const auto& found) -> std::optional<std::string> {
    if (!found) return std::nullopt;
    return found->name;
  };
  device("camera", nameOf(d.camera));
  device("lidar", nameOf(d.lidar));
  device("compass", nameOf(d.compass));
  device("gps", nameOf(d.gps));
  device("display", nameOf(d.display));
  if (d.display) {
    run.robot.push_back({"program.params.display_width_px", std::to_string(d.display->width_px)});
    run.robot.push_back({"program.params.display_height_px", std::to_string(d.display->height_px)});
  }
  if (d.camera)
    run.robot.push_back(
        {"program.params.camera_recognition", d.camera->has_recognition ? "1" : "0"});
  return run;
}

}  // namespace ab::cli
