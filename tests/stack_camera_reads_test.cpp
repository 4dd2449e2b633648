// When the robot stack reads its head camera: at every control step while no grasp runs, never
// while the arm works (the base stands still then and a frame only costs time). A scripted
// sensor port stands in for the simulator: the base stays at its start, the arm reaches each
// commanded pose at once, and every camera() call is counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "robot/arm/arm_model.hpp"
#include "robot/stack/robot_stack.hpp"
#include "sim/episode/robot_knowledge_builder.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

class ScriptedPort : public SensorPort {
 public:
  double time_s() const override { return t_s; }
  EncoderReading encoders() override { return {t_s, 0.0, 0.0}; }
  CompassReading compass() override { return {}; }
  const LidarScan* lidar() override { return nullptr; }
  const CameraImage* camera() override {
    ++camera_reads;
    frame.t_s = t_s;
    frame.width_px = 4;
    frame.height_px = 2;
    frame.rgb.assign(4 * 2 * 3, 60);  // grey: nothing to detect
    return &frame;
  }
  ArmReading arm() override { return arm_reading; }

  double t_s = 0.0;
  int camera_reads = 0;
  CameraImage frame;
  ArmReading arm_reading;
};

TEST(StackCameraReads, NoFrameIsReadWhileTheArmWorks) {
  LoadOptions options;
  // The store with the reference project's waypoint stack (preset grasps), camera on, no lidar map.
  options.overrides = {{"robot.sensors.camera.enabled", "true"},
                       {"robot.sensors.lidar.enabled", "false"},
                       {"mapping.enabled", "false"},
                       {"mission.strategy", "waypoints"},
                       {"mission.waypoints", "[[0, 2.4, -1]]"},
                       {"arm.strategy", "preset"},
                       {"control.controller", "bearing"}};
  const Scenario scenario =
      loadScenarioText(std::string(builtinGroceryYaml()), "grocery.yaml", options).configs[0];
  const ArmModel arm = tiagoSteelArm();
  const RobotKnowledge knowledge = robotKnowledge(scenario);
  const StackSettings settings = stackSettings(scenario);
  RobotStack stack(knowledge, settings, arm, RandomStreams(7));
  ScriptedPort port;
  // A grasp of the high block right where the base stands.
  stack.startRoute(port, {RoutePoint{{0.0, 0.0}, true, 1}});

  int grasp_steps = 0, idle_steps = 0, reads_while_idle = 0;
  std::vector<std::string> events;
  for (int k = 0; k < 3000 && !stack.routeDone(); ++k) {
    port.t_s = k * scenario.sim.control_step_s;
    const bool arm_working = !stack.grasp().idle();
    const int reads_before = port.camera_reads;
    const RobotCommand cmd = stack.step(port, events);
    if (arm_working) {
      ++grasp_steps;
      EXPECT_EQ(port.camera_reads, reads_before) << "camera read at t = " << port.t_s << " s";
    } else {
      ++idle_steps;
      reads_while_idle += port.camera_reads - reads_before;
    }
    if (cmd.arm) {  // the arm is where it was sent, at rest
      port.arm_reading.t_s = port.t_s;
      for (std::size_t i = 0; i < cmd.arm->joints.size(); ++i)
        port.arm_reading.joints[i] = cmd.arm->joints[i];
      port.arm_reading.finger_m = cmd.arm->finger_m;
      port.arm_reading.moving = false;
    }
  }
  EXPECT_TRUE(stack.routeDone());
  // The grasp ran through its states, the base at rest all along.
  EXPECT_GE(grasp_steps, 5);
  EXPECT_NE(std::find(events.begin(), events.end(), "arm drop"), events.end());
  EXPECT_EQ(reads_while_idle, idle_steps);  // every step without a grasp reads the camera
  EXPECT_EQ(stack.perception()->frames(), reads_while_idle);
}

}  // namespace
}  // namespace ab
