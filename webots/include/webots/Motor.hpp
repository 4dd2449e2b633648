// Webots' C++ controller API for aislebench: webots::Motor (rotational or linear).
#pragma once

#include <webots/motor.h>

#include <webots/Device.hpp>

namespace webots {

class PositionSensor;

class Motor : public Device {
 public:
  enum Type { ROTATIONAL = WB_ROTATIONAL, LINEAR = WB_LINEAR };
  explicit Motor(const std::string &name) : Device(name) {}
  explicit Motor(WbDeviceTag tag) : Device(tag) {}

  virtual void setPosition(double position) { wb_motor_set_position(getTag(), position); }
  virtual void setVelocity(double velocity) { wb_motor_set_velocity(getTag(), velocity); }
  virtual void setAcceleration(double a) { wb_motor_set_acceleration(getTag(), a); }
  double getTargetPosition() const { return wb_motor_get_target_position(getTag()); }
  double getMinPosition() const { return wb_motor_get_min_position(getTag()); }
  double getMaxPosition() const { return wb_motor_get_max_position(getTag()); }
  double getVelocity() const { return wb_motor_get_velocity(getTag()); }
  double getMaxVelocity() const { return wb_motor_get_max_velocity(getTag()); }
  double getAcceleration() const { return wb_motor_get_acceleration(getTag()); }
  double getAvailableForce() const { return wb_motor_get_available_force(getTag()); }
  double getMaxForce() const { return wb_motor_get_max_force(getTag()); }
  double getAvailableTorque() const { return wb_motor_get_available_torque(getTag()); }
  double getMaxTorque() const { return wb_motor_get_max_torque(getTag()); }
  Type getType() const { return static_cast<Type>(wb_motor_get_type(getTag())); }
  PositionSensor *getPositionSensor();  // libCppController
};

}  // namespace webots
