// Webots' wb_motor_* functions: commands go straight into the region (the last value before a
// step wins), clamped as Webots clamps them (soft position limits, the maximum velocity).
#include "webots/motor.h"

#include <cmath>
#include <cstdio>

#include "webots/controller/client.hpp"

namespace {

const abwb_device* motor(WbDeviceTag tag, const char* function) {
  return abwb::device_of(tag, ABWB_MOTOR, function);
}

bool has_soft_limits(const abwb_device& d) {
  return !(d.min_position == 0.0 && d.max_position == 0.0);
}

}  // namespace

extern "C" {

void wb_motor_set_position(WbDeviceTag tag, double position) {
  if (std::isnan(position)) {
    std::fprintf(stderr,
                 "Error: wb_motor_set_position() called with an invalid 'position' "
                 "argument (NaN).\n");
    return;
  }
  const abwb_device* d = motor(tag, "wb_motor_set_position");
  if (d == nullptr) return;
  if (std::isfinite(position) && has_soft_limits(*d)) {
    if (position > d->max_position) {
      std::fprintf(stderr,
                   "Warning: wb_motor_set_position(): '%s' too big requested position: "
                   "%g > %g\n",
                   d->name, position, d->max_position);
      position = d->max_position;
    } else if (position < d->min_position) {
      std::fprintf(stderr,
                   "Warning: wb_motor_set_position(): '%s' too low requested position: "
                   "%g < %g\n",
                   d->name, position, d->min_position);
      position = d->min_position;
    }
  }
  abwb_command& c = abwb::command_of(tag);
  c.target_position = position;
  // Back to position control: a speed limit is a magnitude.
  if (std::isfinite(position)) c.velocity = std::fabs(c.velocity);
}

void wb_motor_set_velocity(WbDeviceTag tag, double velocity) {
  if (std::isnan(velocity)) {
    std::fprintf(stderr,
                 "Error: wb_motor_set_velocity() called with an invalid 'velocity' "
                 "argument (NaN).\n");
    return;
  }
  const abwb_device* d = motor(tag, "wb_motor_set_velocity");
  if (d == nullptr) return;
  abwb_command& c = abwb::command_of(tag);
  if (velocity < 0.0 && std::isfinite(c.target_position)) {
    std::fprintf(stderr,
                 "Error: wb_motor_set_velocity() called with negative 'velocity' "
                 "argument in position control mode (%g).\n",
                 c.target_position);
    return;
  }
  if (std::fabs(velocity) > d->max_velocity) {
    std::fprintf(stderr,
                 "Warning: wb_motor_set_velocity(): '%s' requested velocity %g exceeds "
                 "'maxVelocity' = %g\n",
                 d->name, velocity, d->max_velocity);
    velocity = std::copysign(d->max_velocity, velocity);
  }
  c.velocity = velocity;
}

void wb_motor_set_acceleration(WbDeviceTag tag, double acceleration) {
  const abwb_device* d = motor(tag, "wb_motor_set_acceleration");
  if (d == nullptr) return;
  if (std::isnan(acceleration) || (acceleration < 0.0 && acceleration != -1.0)) {
    std::fprintf(stderr,
                 "Error: wb_motor_set_acceleration() called with an invalid "
                 "'acceleration' argument (%g).\n",
                 acceleration);
    return;
  }
  abwb::command_of(tag).acceleration = acceleration;
}

double wb_motor_get_target_position(WbDeviceTag tag) {
  return motor(tag, __func__) ? abwb::command_of(tag).target_position : NAN;
}

double wb_motor_get_min_position(WbDeviceTag tag) {
  const abwb_device* d = motor(tag, __func__);
  return d ? d->min_position : NAN;
}

double wb_motor_get_max_position(WbDeviceTag tag) {
  const abwb_device* d = motor(tag, __func__);
  return d ? d->max_position : NAN;
}

double wb_motor_get_velocity(WbDeviceTag tag) {
  return motor(tag, __func__) ? abwb::command_of(tag).velocity : NAN;
}

double wb_motor_get_max_velocity(WbDeviceTag tag) {
  const abwb_device* d = motor(tag, __func__);
  return d ? d->max_velocity : NAN;
}

double wb_motor_get_acceleration(WbDeviceTag tag) {
  return motor(tag, __func__) ? abwb::command_of(tag).acceleration : NAN;
}

double wb_motor_get_available_force(WbDeviceTag tag) {
  const abwb_device* d = motor(tag, __func__);
  return d ? d->max_torque : NAN;
}

double wb_motor_get_max_force(WbDeviceTag tag) {
  const abwb_device* d = motor(tag, __func__);
  return d ? d->max_torque : NAN;
}

double wb_motor_get_available_torque(WbDeviceTag tag) {
  const abwb_device* d = motor(tag, __func__);
  return d ? d->max_torque : NAN;
}

double wb_motor_get_max_torque(WbDeviceTag tag) {
  const abwb_device* d = motor(tag, __func__);
  return d ? d->max_torque : NAN;
}

WbJointType wb_motor_get_type(WbDeviceTag tag) {
  const abwb_device* d = motor(tag, __func__);
  return d && d->linear ? WB_LINEAR : WB_ROTATIONAL;
}

WbDeviceTag wb_motor_get_position_sensor(WbDeviceTag tag) {
  const abwb_device* d = motor(tag, __func__);
  return d && d->linked >= 0 ? static_cast<WbDeviceTag>(d->linked + 1) : 0;
}

}  // extern "C"
