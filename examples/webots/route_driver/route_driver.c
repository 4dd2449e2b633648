/* A Webots controller in C for the TIAGo in the grocery store, written against Webots' C API
 * (<webots/robot.h>, <webots/motor.h>, ...): it drives the reference project's route, its nine
 * waypoints in the odometry frame (origin at the start, x forward), with the reference project's
 * turn-then-drive method, dead-reckoning from the wheels' position sensors, and reports its pose
 * belief through customData ("pose X Y YAW" in the world frame, its start taken from the GPS and
 * compass). It ends when the route is done. The same file builds and runs in Webots. */
#include <math.h>
#include <stdio.h>
#include <webots/compass.h>
#include <webots/gps.h>
#include <webots/motor.h>
#include <webots/position_sensor.h>
#include <webots/robot.h>

#define MAX_SPEED 7.0      /* rad/s */
#define MAX_SPEED_MS 0.633 /* m/s */
#define AXLE_LENGTH 0.4044 /* m */

static const double kWaypoints[][2] = {{0, 2.4},         {1.1481, 2.5427}, {6.6089, 2.6320},
                                       {7.3597, 2.5050}, {7.34, 1.8},      {5.6903, 1.0026},
                                       {2.5921, 0.9735}, {2.4312, 0.9475}, {0, 1.10}};

static double wrap(double a) { return atan2(sin(a), cos(a)); }

int main(int argc, char **argv) {
  (void)argc;
  (void)argv;
  wb_robot_init();
  const int timestep = (int)wb_robot_get_basic_time_step();
  const WbDeviceTag left = wb_robot_get_device("wheel_left_joint");
  const WbDeviceTag right = wb_robot_get_device("wheel_right_joint");
  wb_motor_set_position(left, INFINITY);
  wb_motor_set_position(right, INFINITY);
  wb_motor_set_velocity(left, 0.0);
  wb_motor_set_velocity(right, 0.0);
  const WbDeviceTag left_sensor = wb_motor_get_position_sensor(left);
  const WbDeviceTag right_sensor = wb_motor_get_position_sensor(right);
  wb_position_sensor_enable(left_sensor, timestep);
  wb_position_sensor_enable(right_sensor, timestep);
  const WbDeviceTag gps = wb_robot_get_device("gps");
  const WbDeviceTag compass = wb_robot_get_device("compass");
  wb_gps_enable(gps, timestep);
  wb_compass_enable(compass, timestep);

  const int count = sizeof kWaypoints / sizeof kWaypoints[0];
  double x = 0, y = 0, theta = 0, last_l = 0, last_r = 0, ox = 0, oy = 0, oyaw = 0;
  int started = 0, next = 0;
  while (wb_robot_step(timestep) != -1 && next < count) {
    const double pl = wb_position_sensor_get_value(left_sensor);
    const double pr = wb_position_sensor_get_value(right_sensor);
    if (!started) {
      const double *north = wb_compass_get_values(compass);
      const double *here = wb_gps_get_values(gps);
      ox = here[0];
      oy = here[1];
      oyaw = atan2(north[0], north[1]);
      last_l = pl;
      last_r = pr;
      started = 1;
      continue;
    }
    const double dt = timestep / 1000.0;
    const double dl = (pl - last_l) / dt / MAX_SPEED * MAX_SPEED_MS * dt;
    const double dr = (pr - last_r) / dt / MAX_SPEED * MAX_SPEED_MS * dt;
    last_l = pl;
    last_r = pr;
    x += (dl + dr) / 2.0 * cos(theta);
    y += (dl + dr) / 2.0 * sin(theta);
    theta += (dr - dl) / AXLE_LENGTH;
    char pose[96];
    snprintf(pose, sizeof pose, "pose %.6f %.6f %.6f", ox + x * cos(oyaw) - y * sin(oyaw),
             oy + x * sin(oyaw) + y * cos(oyaw), wrap(oyaw + theta));
    wb_robot_set_custom_data(pose);

    const double gx = kWaypoints[next][0], gy = kWaypoints[next][1];
    if (hypot(gx - x, gy - y) < 0.05) {
      wb_motor_set_velocity(left, 0.0);
      wb_motor_set_velocity(right, 0.0);
      ++next;
      continue;
    }
    const double bearing = wrap(atan2(gy - y, gx - x) - theta);
    double vl = MAX_SPEED * 0.6, vr = MAX_SPEED * 0.6;
    if (fabs(bearing) > 0.05) {
      vr = (bearing > 0 ? 1 : -1) * MAX_SPEED * 0.3;
      vl = -vr;
    }
    wb_motor_set_velocity(left, vl);
    wb_motor_set_velocity(right, vr);
  }
  wb_robot_cleanup();
  return 0;
}
