// The store's TIAGo devices and the device table's layout; see robot_devices.hpp.
#include "webots/host/robot_devices.hpp"

#include <cstring>
#include <stdexcept>

#include "robot/arm/arm_model.hpp"

namespace ab::webots {
namespace {

abwb_device named(const std::string& name, int type) {
  abwb_device d{};
  if (name.size() >= ABWB_NAME_BYTES) throw std::invalid_argument("device name too long: " + name);
  std::memcpy(d.name, name.c_str(), name.size() + 1);
  d.type = type;
  d.linked = -1;
  return d;
}

// URDF efforts (N·m, N for the prismatic joints) in the arm's joint order.
constexpr double kArmEffort[kArmJointCount] = {2000, 43, 43, 26, 26, 3, 6.6, 6.6};

}  // namespace

int RobotDevices::find(const std::string& name) const {
  for (std::size_t i = 0; i < devices.size(); ++i)
    if (name == devices[i].name) return static_cast<int>(i);
  return -1;
}

int RobotDevices::add(const abwb_device& device) {
  if (devices.size() >= ABWB_MAX_DEVICES) throw std::invalid_argument("too many devices");
  if (find(device.name) >= 0)
    throw std::invalid_argument("two devices named '" + std::string(device.name) + "'");
  devices.push_back(device);
  return static_cast<int>(devices.size()) - 1;
}

int RobotDevices::addJoint(const std::string& name, bool linear, double min_position,
                           double max_position, double max_velocity, double max_acceleration,
                           double max_torque) {
  abwb_device motor = named(name, ABWB_MOTOR);
  motor.linear = linear ? 1 : 0;
  motor.min_position = min_position;
  motor.max_position = max_position;
  motor.max_velocity = max_velocity;
  motor.max_acceleration = max_acceleration;
  motor.max_torque = max_torque;
  abwb_device sensor = motor;
  std::memset(sensor.name, 0, sizeof sensor.name);
  const std::string sensor_name = name + "_sensor";
  std::memcpy(sensor.name, sensor_name.c_str(), sensor_name.size() + 1);
  sensor.type = ABWB_POSITION_SENSOR;
  const int m = add(motor);
  const int s = add(sensor);
  devices[static_cast<std::size_t>(m)].linked = s;
  devices[static_cast<std::size_t>(s)].linked = m;
  return m;
}

std::size_t RobotDevices::layOut(std::uint64_t first_offset) {
  std::uint64_t at = first_offset;
  for (abwb_device& d : devices) {
    std::uint64_t bytes = 0;
    if (d.type == ABWB_LIDAR)
      bytes = sizeof(float) * static_cast<std::uint64_t>(d.horizontal_resolution) *
              static_cast<std::uint64_t>(d.number_of_layers);
    else if (d.type == ABWB_CAMERA)
      bytes = 4ull * static_cast<std::uint64_t>(d.width) * static_cast<std::uint64_t>(d.height) +
              sizeof(abwb_recognized) * ABWB_MAX_RECOGNIZED;
    else if (d.type == ABWB_DISPLAY)
      bytes = 4ull * static_cast<std::uint64_t>(d.width) * static_cast<std::uint64_t>(d.height);
    d.data_offset = bytes ? at : 0;
    d.data_bytes = bytes;
    at += (bytes + 63) / 64 * 64;
  }
  return static_cast<std::size_t>(at - first_offset);
}

RobotDevices tiagoDevices(const RobotKnowledge& knowledge, const DeviceChoices& choices) {
  const auto name = [](const std::string& chosen, const char* tiago) {
    return chosen.empty() ? std::string(tiago) : chosen;
  };
  const auto present = [](const std::string& chosen) { return chosen != "none"; };
  RobotDevices r;
  r.basic_time_step_ms = knowledge.control_step_s * 1000.0;
  const ArmModel arm = tiagoSteelArm();
  // Webots' TIAGo joints: the head, the torso and arm (TIAGo Steel model), the wheels
  // (continuous: no limits), the fingers. Motors accelerate without limit but the wheels
  // (the base's motor acceleration limit).
  r.addJoint("head_1_joint", false, -1.24, 1.24, 3.0, -1.0, 5.197);
  r.addJoint("head_2_joint", false, -0.98, 0.79, 3.0, -1.0, 2.77);
  for (int j = 0; j < kArmJointCount; ++j) {
    const JointSpec& s = arm.joints[static_cast<std::size_t>(j)];
    r.addJoint(kArmJointNames[j], s.prismatic, s.lower, s.upper, s.velocity, -1.0, kArmEffort[j]);
  }
  r.addJoint("wheel_left_joint", false, 0.0, 0.0, 10.1523, 5.0762, 10.0);
  r.addJoint("wheel_right_joint", false, 0.0, 0.0, 10.1523, 5.0762, 10.0);
  for (const char* finger : {"gripper_left_finger_joint", "gripper_right_finger_joint"})
    r.addJoint(finger, true, 0.0, arm.finger_max_m, arm.finger_speed_m_s, -1.0, 16.0);

  const LidarGeometry& lidar = knowledge.robot.lidar;
  if (lidar.present && present(choices.lidar)) {
    abwb_device d = named(name(choices.lidar, kLidarName), ABWB_LIDAR);
    d.horizontal_resolution = lidar.rays;
    d.number_of_layers = 1;
    d.fov = lidar.fov_rad;
    d.vertical_fov = 0.0;
    d.min_range = lidar.range_min_m;
    d.max_range = lidar.range_max_m;
    d.frequency = 10.0;  // the URG-04LX-UG01's scan rate (Webots' defaultFrequency)
    r.add(d);
  }
  const CameraParams& camera = knowledge.robot.camera;
  if (camera.enabled && present(choices.camera)) {
    abwb_device d = named(name(choices.camera, "camera"), ABWB_CAMERA);
    d.width = camera.width_px;
    d.height = camera.height_px;
    d.camera_fov = camera.hfov_rad;
    d.has_recognition = choices.camera_recognition ? 1 : 0;
    r.add(d);
  }
  if (present(choices.display)) {
    abwb_device display = named(name(choices.display, "display"), ABWB_DISPLAY);
    display.width = choices.display_width_px;
    display.height = choices.display_height_px;
    r.add(display);
  }
  if (present(choices.compass)) r.add(named(name(choices.compass, "compass"), ABWB_COMPASS));
  if (present(choices.gps)) r.add(named(name(choices.gps, "gps"), ABWB_GPS));
  return r;
}

}  // namespace ab::webots
