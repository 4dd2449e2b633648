// Webots' C++ controller API for aislebench: webots::PositionSensor (rad or m, NaN before the
// first sample).
#pragma once

#include <webots/position_sensor.h>

#include <webots/Device.hpp>

namespace webots {

class Motor;

class PositionSensor : public Device {
 public:
  enum Type { ROTATIONAL = WB_ROTATIONAL, LINEAR = WB_LINEAR };
  explicit PositionSensor(const std::string &name) : Device(name) {}
  explicit PositionSensor(WbDeviceTag tag) : Device(tag) {}

  virtual void enable(int samplingPeriod) { wb_position_sensor_enable(getTag(), samplingPeriod); }
  virtual void disable() { wb_position_sensor_disable(getTag()); }
  int getSamplingPeriod() const { return wb_position_sensor_get_sampling_period(getTag()); }
  double getValue() const { return wb_position_sensor_get_value(getTag()); }
  Type getType() const { return static_cast<Type>(wb_position_sensor_get_type(getTag())); }
  Motor *getMotor();  // libCppController
};

}  // namespace webots
