/* The controller bench_webots_channel.cpp runs: a typical control step (two wheel speeds set,
 * one encoder read) then wb_robot_step, until the episode ends. */
#include <math.h>
#include <webots/motor.h>
#include <webots/position_sensor.h>
#include <webots/robot.h>

int main(void) {
  wb_robot_init();
  WbDeviceTag left = wb_robot_get_device("wheel_left_joint");
  WbDeviceTag right = wb_robot_get_device("wheel_right_joint");
  WbDeviceTag encoder = wb_robot_get_device("wheel_left_joint_sensor");
  wb_motor_set_position(left, INFINITY);
  wb_motor_set_position(right, INFINITY);
  wb_position_sensor_enable(encoder, 32);
  double speed = 0.0;
  while (wb_robot_step(32) != -1) {
    speed = fmod(speed + 0.01, 5.0);
    const double reading = wb_position_sensor_get_value(encoder);
    wb_motor_set_velocity(left, speed);
    wb_motor_set_velocity(right, isnan(reading) ? speed : fmax(0.0, speed - 1e-6 * reading));
  }
  wb_robot_cleanup();
  return 0;
}
