// RobotKnowledge from a Scenario; see robot_knowledge_builder.hpp.
#include "core/batch/robot_knowledge_builder.hpp"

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
  k.control = scenario.control;
  k.mapping = scenario.mapping;
  k.localization = scenario.localization;
  k.exploration = scenario.exploration;
  k.planner = scenario.planner;
  k.perception = scenario.perception;
  k.arm = scenario.arm;
  return k;
}

}  // namespace ab
