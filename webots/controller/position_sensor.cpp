// Webots' wb_position_sensor_* functions: the joint's encoder as the episode last sampled it
// (NaN before the first sample, as Webots documents).
#include "webots/position_sensor.h"

#include <cmath>

#include "webots/controller/client.hpp"

namespace {

const abwb_device* sensor(WbDeviceTag tag, const char* function) {
  return abwb::device_of(tag, ABWB_POSITION_SENSOR, function);
}

}  // namespace

extern "C" {

void wb_position_sensor_enable(WbDeviceTag tag, int sampling_period) {
  if (sensor(tag, __func__) == nullptr) return;
  abwb::command_of(tag).sampling_period_ms = sampling_period > 0 ? sampling_period : 0;
}

void wb_position_sensor_disable(WbDeviceTag tag) {
  if (sensor(tag, __func__) != nullptr) abwb::command_of(tag).sampling_period_ms = 0;
}

int wb_position_sensor_get_sampling_period(WbDeviceTag tag) {
  return sensor(tag, __func__) ? abwb::command_of(tag).sampling_period_ms : 0;
}

double wb_position_sensor_get_value(WbDeviceTag tag) {
  if (sensor(tag, __func__) == nullptr) return NAN;
  return abwb::has_sample(tag) ? abwb::reading_of(tag).values[0] : NAN;
}

WbJointType wb_position_sensor_get_type(WbDeviceTag tag) {
  const abwb_device* d = sensor(tag, __func__);
  return d && d->linear ? WB_LINEAR : WB_ROTATIONAL;
}

WbDeviceTag wb_position_sensor_get_motor(WbDeviceTag tag) {
  const abwb_device* d = sensor(tag, __func__);
  return d && d->linked >= 0 ? static_cast<WbDeviceTag>(d->linked + 1) : 0;
}

}  // extern "C"
