// Webots' C++ controller API for aislebench: webots::GPS (world metres and m/s, NaN before the
// first sample).
#pragma once

#include <webots/gps.h>

#include <webots/Device.hpp>

namespace webots {

class GPS : public Device {
 public:
  enum CoordinateSystem { LOCAL = WB_GPS_LOCAL_COORDINATE, WGS84 = WB_GPS_WGS84_COORDINATE };
  explicit GPS(const std::string &name) : Device(name) {}
  explicit GPS(WbDeviceTag tag) : Device(tag) {}

  virtual void enable(int samplingPeriod) { wb_gps_enable(getTag(), samplingPeriod); }
  virtual void disable() { wb_gps_disable(getTag()); }
  int getSamplingPeriod() const { return wb_gps_get_sampling_period(getTag()); }
  const double *getValues() const { return wb_gps_get_values(getTag()); }
  double getSpeed() const { return wb_gps_get_speed(getTag()); }
  const double *getSpeedVector() const { return wb_gps_get_speed_vector(getTag()); }
  CoordinateSystem getCoordinateSystem() const {
    return static_cast<CoordinateSystem>(wb_gps_get_coordinate_system(getTag()));
  }
};

}  // namespace webots
