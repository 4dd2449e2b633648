// Webots' C++ controller API for aislebench: webots::Device, the base of every device class,
// over the C functions of libController (C++ controllers link CppController and Controller).
#pragma once

#include <webots/device.h>
#include <webots/robot.h>

#include <string>

namespace webots {

class Device {
 public:
  explicit Device(const std::string &name) : tag_(wb_robot_get_device(name.c_str())), name_(name) {}
  virtual ~Device() = default;
  Device(const Device &) = delete;
  Device &operator=(const Device &) = delete;

  const std::string &getName() const { return name_; }
  int getNodeType() const { return wb_device_get_node_type(tag_); }
  WbDeviceTag getTag() const { return tag_; }

 protected:
  explicit Device(WbDeviceTag tag) : tag_(tag), name_(wb_device_get_name(tag)) {}

 private:
  friend class Robot;
  WbDeviceTag tag_;
  std::string name_;
};

}  // namespace webots
