// Webots' C++ controller API for aislebench: webots::Compass (north vector in the device's
// frame, NaN before the first sample).
#pragma once

#include <webots/compass.h>

#include <webots/Device.hpp>

namespace webots {

class Compass : public Device {
 public:
  explicit Compass(const std::string &name) : Device(name) {}
  explicit Compass(WbDeviceTag tag) : Device(tag) {}

  virtual void enable(int samplingPeriod) { wb_compass_enable(getTag(), samplingPeriod); }
  virtual void disable() { wb_compass_disable(getTag()); }
  int getSamplingPeriod() const { return wb_compass_get_sampling_period(getTag()); }
  const double *getValues() const { return wb_compass_get_values(getTag()); }
};

}  // namespace webots
