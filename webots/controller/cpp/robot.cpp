// libCppController: the parts of Webots' C++ classes that need the Robot (one per process, the
// device objects by tag) and the refused Supervisor, over libController's C functions.
#include <cstdio>
#include <cstdlib>
#include <webots/Robot.hpp>
#include <webots/Supervisor.hpp>

extern "C" void abwb_supervisor_refuse(void);

namespace webots {
namespace {

// The process's one Robot (Webots' rule), for Robot::getInstance and the device look-ups.
Robot *the_robot = nullptr;

}  // namespace

Robot::Robot() {
  if (the_robot != nullptr) {
    std::fprintf(stderr, "Error: only one Robot instance can be created per controller process.\n");
    std::exit(1);
  }
  the_robot = this;
  wb_robot_init();
}

Robot::~Robot() {
  wb_robot_cleanup();
  if (the_robot == this) the_robot = nullptr;
}

Robot *Robot::getInstance() { return the_robot; }

Device *Robot::getDeviceFromTag(WbDeviceTag tag) {
  if (tag == 0) return nullptr;
  auto found = devices_.find(tag);
  if (found != devices_.end()) return found->second.get();
  std::unique_ptr<Device> device;
  switch (wb_device_get_node_type(tag)) {
    case WB_NODE_ROTATIONAL_MOTOR:
    case WB_NODE_LINEAR_MOTOR:
      device = std::make_unique<Motor>(tag);
      break;
    case WB_NODE_POSITION_SENSOR:
      device = std::make_unique<PositionSensor>(tag);
      break;
    case WB_NODE_LIDAR:
      device = std::make_unique<Lidar>(tag);
      break;
    case WB_NODE_CAMERA:
      device = std::make_unique<Camera>(tag);
      break;
    case WB_NODE_COMPASS:
      device = std::make_unique<Compass>(tag);
      break;
    case WB_NODE_GPS:
      device = std::make_unique<GPS>(tag);
      break;
    case WB_NODE_DISPLAY:
      device = std::make_unique<Display>(tag);
      break;
    default:
      return nullptr;
  }
  Device *result = device.get();
  devices_.emplace(tag, std::move(device));
  return result;
}

Device *Robot::getDevice(const std::string &name) {
  return getDeviceFromTag(wb_robot_get_device(name.c_str()));
}

Device *Robot::getDeviceByIndex(int index) {
  return getDeviceFromTag(wb_robot_get_device_by_index(index));
}

PositionSensor *Motor::getPositionSensor() {
  Robot *robot = Robot::getInstance();
  const WbDeviceTag sensor = wb_motor_get_position_sensor(getTag());
  return robot ? dynamic_cast<PositionSensor *>(robot->getDeviceFromTag(sensor)) : nullptr;
}

Motor *PositionSensor::getMotor() {
  Robot *robot = Robot::getInstance();
  const WbDeviceTag motor = wb_position_sensor_get_motor(getTag());
  return robot ? dynamic_cast<Motor *>(robot->getDeviceFromTag(motor)) : nullptr;
}

Supervisor::Supervisor() { abwb_supervisor_refuse(); }

}  // namespace webots
