// Webots' C++ controller API for aislebench: webots::Robot, one per process (a second one is an
// error that ends the controller, as in Webots); it owns the device objects it hands out.
#pragma once

#include <webots/robot.h>

#include <map>
#include <memory>
#include <string>
#include <webots/Camera.hpp>
#include <webots/Compass.hpp>
#include <webots/Device.hpp>
#include <webots/Display.hpp>
#include <webots/GPS.hpp>
#include <webots/Keyboard.hpp>
#include <webots/Lidar.hpp>
#include <webots/Motor.hpp>
#include <webots/PositionSensor.hpp>

namespace webots {

class Robot {
 public:
  Robot();
  virtual ~Robot();
  Robot(const Robot &) = delete;
  Robot &operator=(const Robot &) = delete;

  static Robot *getInstance();

  virtual int step(int duration) { return wb_robot_step(duration); }
  double getTime() const { return wb_robot_get_time(); }
  double getBasicTimeStep() const { return wb_robot_get_basic_time_step(); }
  std::string getName() const { return wb_robot_get_name(); }
  std::string getModel() const { return wb_robot_get_model(); }
  std::string getCustomData() const { return wb_robot_get_custom_data(); }
  void setCustomData(const std::string &data) { wb_robot_set_custom_data(data.c_str()); }
  bool getSupervisor() const { return false; }
  int getNumberOfDevices() const { return wb_robot_get_number_of_devices(); }

  Device *getDevice(const std::string &name);
  Device *getDeviceByIndex(int index);
  Keyboard *getKeyboard() { return &keyboard_; }
  Camera *getCamera(const std::string &name) { return dynamic_cast<Camera *>(getDevice(name)); }
  Compass *getCompass(const std::string &name) { return dynamic_cast<Compass *>(getDevice(name)); }
  Display *getDisplay(const std::string &name) { return dynamic_cast<Display *>(getDevice(name)); }
  GPS *getGPS(const std::string &name) { return dynamic_cast<GPS *>(getDevice(name)); }
  Lidar *getLidar(const std::string &name) { return dynamic_cast<Lidar *>(getDevice(name)); }
  Motor *getMotor(const std::string &name) { return dynamic_cast<Motor *>(getDevice(name)); }
  PositionSensor *getPositionSensor(const std::string &name) {
    return dynamic_cast<PositionSensor *>(getDevice(name));
  }

  // The device object for a tag (libCppController's use, as Motor::getPositionSensor).
  Device *getDeviceFromTag(WbDeviceTag tag);

 private:
  std::map<WbDeviceTag, std::unique_ptr<Device>> devices_;
  Keyboard keyboard_;
};

}  // namespace webots
