// Webots' wb_compass_*, wb_gps_* and wb_keyboard_* functions. Compass: the north vector in the
// device's frame; GPS: its position in world metres and its speed in m/s; both NaN before the
// first sample. The keyboard of a batch episode never has a key: -1.
#include <cmath>
#include <cstdio>

#include "webots/compass.h"
#include "webots/controller/client.hpp"
#include "webots/gps.h"
#include "webots/keyboard.h"

namespace {

void set_period(WbDeviceTag tag, int type, int period_ms, const char* function) {
  if (abwb::device_of(tag, type, function) == nullptr) return;
  abwb::command_of(tag).sampling_period_ms = period_ms > 0 ? period_ms : 0;
}

int get_period(WbDeviceTag tag, int type, const char* function) {
  return abwb::device_of(tag, type, function) ? abwb::command_of(tag).sampling_period_ms : 0;
}

// A copy of the reading's 3-vector (NaN before the first sample), valid until the next step.
const double* values(WbDeviceTag tag, double* copy) {
  const bool sampled = abwb::has_sample(tag);
  for (int k = 0; k < 3; ++k) copy[k] = sampled ? abwb::reading_of(tag).values[k] : NAN;
  return copy;
}

}  // namespace

extern "C" {

void wb_compass_enable(WbDeviceTag tag, int sampling_period) {
  set_period(tag, ABWB_COMPASS, sampling_period, __func__);
}

void wb_compass_disable(WbDeviceTag tag) { set_period(tag, ABWB_COMPASS, 0, __func__); }

int wb_compass_get_sampling_period(WbDeviceTag tag) {
  return get_period(tag, ABWB_COMPASS, __func__);
}

const double* wb_compass_get_values(WbDeviceTag tag) {
  if (abwb::device_of(tag, ABWB_COMPASS, __func__) == nullptr) return nullptr;
  return values(tag, abwb::cache_of(tag).compass_values);
}

void wb_gps_enable(WbDeviceTag tag, int sampling_period) {
  set_period(tag, ABWB_GPS, sampling_period, __func__);
}

void wb_gps_disable(WbDeviceTag tag) { set_period(tag, ABWB_GPS, 0, __func__); }

int wb_gps_get_sampling_period(WbDeviceTag tag) { return get_period(tag, ABWB_GPS, __func__); }

const double* wb_gps_get_values(WbDeviceTag tag) {
  if (abwb::device_of(tag, ABWB_GPS, __func__) == nullptr) return nullptr;
  return values(tag, abwb::cache_of(tag).gps_values);
}

double wb_gps_get_speed(WbDeviceTag tag) {
  if (abwb::device_of(tag, ABWB_GPS, __func__) == nullptr) return NAN;
  return abwb::has_sample(tag) ? abwb::reading_of(tag).speed : NAN;
}

// The channel carries the speed, not its direction: the vector is NaN (documented).
const double* wb_gps_get_speed_vector(WbDeviceTag tag) {
  if (abwb::device_of(tag, ABWB_GPS, __func__) == nullptr) return nullptr;
  double* v = abwb::cache_of(tag).gps_speed_vector;
  v[0] = v[1] = v[2] = NAN;
  return v;
}

WbGpsCoordinateSystem wb_gps_get_coordinate_system(WbDeviceTag) { return WB_GPS_LOCAL_COORDINATE; }

void wb_keyboard_enable(int sampling_period) {
  abwb::client().region->keyboard_period_ms = sampling_period > 0 ? sampling_period : 0;
}

void wb_keyboard_disable(void) { abwb::client().region->keyboard_period_ms = 0; }

int wb_keyboard_get_sampling_period(void) { return abwb::client().region->keyboard_period_ms; }

int wb_keyboard_get_key(void) { return -1; }

}  // extern "C"
