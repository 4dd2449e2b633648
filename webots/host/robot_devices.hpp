// The devices a Webots controller finds on its robot, by the names Webots gives them: the table
// the episode writes into the channel before the controller starts. The store's TIAGo carries
// the devices of the reference world's TiagoSteel (its joints' motors and `_sensor` position
// sensors, the Hokuyo URG-04LX-UG01 lidar, and the camera, display, compass and GPS its slots
// hold); a Webots world's robot brings the devices its file gives.
#pragma once

#include <string>
#include <vector>

#include "robot/api/robot_knowledge.hpp"
#include "webots/channel/abwb_channel.h"

namespace ab::webots {

struct RobotDevices {
  std::string name = "TIAGo Steel";
  std::string model = "TIAGo Steel";
  std::string custom_data;
  double basic_time_step_ms = 32.0;
  std::vector<abwb_device> devices;  // data_offset and data_bytes not yet laid out

  // The device's index, or -1.
  int find(const std::string& name) const;
  // Adds a motor with its position sensor `<name>_sensor` (Webots' TIAGo naming), linked both
  // ways; returns the motor's index.
  int addJoint(const std::string& name, bool linear, double min_position, double max_position,
               double max_velocity, double max_acceleration, double max_torque);
  int add(const abwb_device& device);
  // The bulk bytes the devices need, and each device's offset from `first_offset` on.
  std::size_t layOut(std::uint64_t first_offset);
};

// What a world's robot node says of the devices beyond the joints: their names ("" keeps the
// TIAGo's, "none": the robot has no such device), the display's size and whether the camera
// recognises objects.
struct DeviceChoices {
  std::string camera, display, lidar, compass, gps;
  int display_width_px = 360;  // the reference world's map display
  int display_height_px = 360;
  bool camera_recognition = true;  // the reference world's camera has a Recognition node
};

// The store's TIAGo as its software believes it to be: the lidar and camera of `knowledge`,
// the joints of the TIAGo Steel model, the other devices as `choices` says. The basic time
// step is the control step.
RobotDevices tiagoDevices(const RobotKnowledge& knowledge, const DeviceChoices& choices = {});

// Names of the devices Webots' TIAGo joints drive, in the arm's joint order.
inline constexpr const char* kArmJointNames[] = {"torso_lift_joint", "arm_1_joint", "arm_2_joint",
                                                 "arm_3_joint",      "arm_4_joint", "arm_5_joint",
                                                 "arm_6_joint",      "arm_7_joint"};
inline constexpr const char* kLidarName = "Hokuyo URG-04LX-UG01";

}  // namespace ab::webots
