// Cross-key validation of one parsed configuration; see validate.hpp.
#include "sim/scenario/validate.hpp"

#include <cmath>
#include <filesystem>

#include "robot/api/input_error.hpp"
#include "sim/scenario/shelf_slots.hpp"
#include "sim/scenario/value_aliases.hpp"

namespace ab {

std::optional<Problem> robotProblem(const RobotParams& r) {
  const LidarParams& l = r.lidar;
  if (l.range_min_m >= l.range_max_m) {
    return Problem{"robot.sensors.lidar.range_min_m", "range_min_m (" + numberText(l.range_min_m) +
                                                          ") must be below range_max_m (" +
                                                          numberText(l.range_max_m) + ")"};
  }
  if (l.mask_first > l.mask_last) {
    return Problem{"robot.sensors.lidar.mask_first", "mask_first must not exceed mask_last"};
  }
  if (l.mask_last >= l.rays) {
    return Problem{"robot.sensors.lidar.mask_last", "mask_last (" + std::to_string(l.mask_last) +
                                                        ") must be a ray index below rays (" +
                                                        std::to_string(l.rays) + ")"};
  }
  return std::nullopt;
}

double layoutBlockSize(const World& world) {
  return world.blocks.empty() ? Block{}.size_m : world.blocks.front().size_m;
}

void validateScenario(const Scenario& s, const ParseState& state) {
  const auto fail = [&state](const std::string& key, const std::string& message) {
    const Location at = state.where(key);
    throw InputError(at.file, at.line, key, message);
  };

  // The controller runs every k physics steps, so the ratio must be a whole number.
  const double ratio = s.sim.control_step_s / s.sim.physics_step_s;
  if (std::round(ratio) < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    fail("sim.control_step_s", "control_step_s (" + numberText(s.sim.control_step_s) +
                                   ") must be a whole multiple of physics_step_s (" +
                                   numberText(s.sim.physics_step_s) + ")");
  }
  if (s.sim.max_time_s < s.sim.control_step_s) {
    fail("sim.max_time_s", "max_time_s must be at least one control step");
  }

  if (const auto p = robotProblem(s.robot)) fail(p->key, p->message);

  const World& w = s.world;
  const Pose2& start = s.robot.start;
  if (std::abs(start.x_m - w.floor_center_m[0]) > 0.5 * w.floor_size_m[0] ||
      std::abs(start.y_m - w.floor_center_m[1]) > 0.5 * w.floor_size_m[1]) {
    fail("robot.start.x_m", "the start pose lies outside the floor");
  }
  for (std::size_t i = 0; i < w.shelves.size(); ++i) {
    for (double h : w.shelves[i].board_heights_m) {
      if (h >= w.shelves[i].height_m) {
        const std::string key = "world.shelves[" + std::to_string(i) + "].board_heights_m";
        fail(key, "board height " + numberText(h) + " is not below the shelf's height_m");
      }
    }
  }

  // What the mission needs: the autonomous mission sees blocks with the camera, explores on the
  // lidar map and grasps where it sees them (the reference project's presets only fit the
  // reference project's stops).
  std::unique_ptr<Mission> mission;
  try {
    mission = makeMission(s.mission, *s.components);
  } catch (const std::exception& e) {
    fail("mission.strategy", e.what());
  }
  const MissionProtocol protocol = mission->protocol();
  const std::string need = " (mission '" + s.mission.strategy + "' needs it)";
  if (protocol.needs_camera && !s.robot.camera.enabled)
    fail("robot.sensors.camera.enabled", "must be true" + need);
  if (protocol.needs_lidar_map && !s.robot.lidar.enabled)
    fail("robot.sensors.lidar.enabled", "must be true" + need);
  if (protocol.needs_lidar_map && !s.mapping.enabled)
    fail("mapping.enabled", "must be true" + need);
  if (protocol.needs_ik_arm && s.arm.strategy != "ik") fail("arm.strategy", "must be ik" + need);
  if (protocol.runs < 1)
    fail("mission.strategy", "mission '" + s.mission.strategy + "' has no runs");

  // Plan queries need no camera, arm or map, only room for goals that far apart.
  if (protocol.task == MissionTask::PlanQueries) {
    const double diagonal_m = std::hypot(w.floor_size_m[0], w.floor_size_m[1]);
    if (s.mission.queries.min_distance_m >= diagonal_m)
      fail("mission.queries.min_distance_m",
           "min_distance_m (" + numberText(s.mission.queries.min_distance_m) +
               ") must be below the floor's diagonal (" + numberText(diagonal_m) + ")");
  }

  if (s.randomize.blocks) {
    const std::size_t slots = shelfSlots(w, layoutBlockSize(w)).size();
    if (static_cast<std::size_t>(s.randomize.block_count) > slots) {
      fail("randomize.block_count", "block_count " + std::to_string(s.randomize.block_count) +
                                        " exceeds the " + std::to_string(slots) +
                                        " free shelf slots");
    }
  }
}

void resolveComponents(Scenario& s, const ParseState& state) {
  const auto fail = [&state](const std::string& key, const std::string& message) {
    const Location at = state.where(key);
    throw InputError(at.file, at.line, key, message);
  };
  // A named component of `table` with its parameters: the name must be registered and the
  // parameters must fit the component's own schema (then they are resolved with its defaults).
  const auto resolve = [&fail, &state](const auto& table, const std::string& kind,
                                       const std::string& name_key, const std::string& name,
                                       const std::string& params_key, ComponentParams& params) {
    const auto* entry = table.find(name);
    const std::string old = aliasesOf(name_key);
    if (!entry)
      fail(name_key, "unknown " + kind + " '" + name + "'; registered: " + table.names() +
                         (old.empty() ? std::string() : " (old spellings: " + old + ")"));
    const auto [param, problem] = checkParams(entry->params, params);
    if (!problem.empty())
      fail(params_key + "." + param, problem + " (" + kind + " '" + entry->name + "')");
    params = resolveParams(entry->params, params);
    // A file a parameter names is found from the scenario file that names it (as plugins: are).
    for (const ParamSpec& spec : entry->params) {
      if (!spec.path) continue;
      const Location at = state.where(params_key + "." + spec.name);
      if (at.file.empty() || at.file == "--set" || at.file.rfind('<', 0) == 0) continue;
      std::vector<std::string> files = params.texts(spec.name);
      for (std::string& f : files)
        if (!f.empty() && std::filesystem::path(f).is_relative())
          f = std::filesystem::absolute(std::filesystem::path(at.file).parent_path() / f)
                  .lexically_normal()
                  .string();
      params.setTexts(spec.name, std::move(files));
    }
  };
  resolve(s.components->missions, "mission", "mission.strategy", s.mission.strategy,
          "mission.params", s.mission.params);
  resolve(s.components->programs, "robot program", "program.name", s.program.name, "program.params",
          s.program.params);
  resolve(s.components->controllers, "controller", "control.controller", s.control.controller,
          "control.params", s.control.params);
  resolve(s.components->planners, "planner", "planner.name", s.planner.name, "planner.params",
          s.planner.params);
  resolve(s.components->smoothers, "path smoother", "planner.smoother", s.planner.smoother,
          "planner.smoother_params", s.planner.smoother_params);
  resolve(s.components->localizers, "localizer", "localization.method", s.localization.method,
          "localization.params", s.localization.params);
  resolve(s.components->explorers, "exploration strategy", "exploration.strategy",
          s.exploration.strategy, "exploration.params", s.exploration.params);
  resolve(s.components->detectors, "block detector", "perception.detector", s.perception.detector,
          "perception.params", s.perception.params);
}

}  // namespace ab
