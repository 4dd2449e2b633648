// RobotKnowledge and the built-in stack's settings from a Scenario; see
// robot_knowledge_builder.hpp.
#include "sim/episode/robot_knowledge_builder.hpp"

namespace ab {

StorePlan storePlan(const World& world) { return static_cast<const StorePlan&>(world); }

RobotKnowledge robotKnowledge(const Scenario& scenario) {
  RobotKnowledge k;
  k.store = storePlan(scenario.world);
  k.start = scenario.robot.start;
  k.robot.footprint_radius_m = scenario.robot.base.footprint_radius_m;
  k.robot.odometry = scenario.odometry;
  const LidarParams& lidar = scenario.robot.lidar;
  k.robot.lidar = {lidar.enabled,     lidar.rays,    lidar.fov_rad,   lidar.range_min_m,
                   lidar.range_max_m, lidar.rate_hz, lidar.mount_x_m, lidar.mount_y_m};
  k.robot.camera = scenario.robot.camera;  // the intrinsics, not the simulator's image noise
  k.control_step_s = scenario.sim.control_step_s;
  k.mission = scenario.mission;
  return k;
}

StackSettings stackSettings(const Scenario& scenario) {
  StackSettings s;
  s.control = scenario.control;
  s.mapping = scenario.mapping;
  s.localization = scenario.localization;
  s.exploration = scenario.exploration;
  s.planner = scenario.planner;
  s.perception = scenario.perception;
  s.arm = scenario.arm;
  return s;
}

ComponentParams programParams(const Scenario& scenario,
                              std::shared_ptr<const StackSettings> settings) {
  ComponentParams p = scenario.program.params;
  p.shareSettings(std::move(settings));
  return p;
}

}  // namespace ab
