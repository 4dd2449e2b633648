/* A test controller in C against Webots' headers, for tests/webots_controller_c_test.cpp: its
 * first argument names the behaviour to show, and it prints what it read, one "key value" a
 * line, for the test to compare with the fake episode's synthetic readings. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <webots/camera.h>
#include <webots/compass.h>
#include <webots/display.h>
#include <webots/gps.h>
#include <webots/keyboard.h>
#include <webots/lidar.h>
#include <webots/motor.h>
#include <webots/position_sensor.h>
#include <webots/robot.h>
#include <webots/supervisor.h>

static int run_steps(void) {
  int steps = 0;
  while (wb_robot_step(32) != -1) ++steps;
  printf("steps %d\n", steps);
  printf("time %.3f\n", wb_robot_get_time());
  printf("again %d\n", wb_robot_step(32));
  return 0;
}

static int run_motors(void) {
  WbDeviceTag arm = wb_robot_get_device("arm_1_joint");
  WbDeviceTag wheel = wb_robot_get_device("wheel_left_joint");
  WbDeviceTag finger = wb_robot_get_device("gripper_left_finger_joint");
  wb_motor_set_position(arm, 1.0);
  wb_motor_set_position(arm, 1.5);   /* the last value before the step wins */
  wb_motor_set_velocity(arm, 100.0); /* clamped to 1.95 */
  wb_motor_set_position(wheel, INFINITY);
  wb_motor_set_velocity(wheel, -3.0);
  wb_motor_set_velocity(finger, -0.01); /* refused in position control */
  printf("max_velocity %g\n", wb_motor_get_max_velocity(arm));
  printf("min_position %g\n", wb_motor_get_min_position(arm));
  printf("max_position %g\n", wb_motor_get_max_position(arm));
  printf("type %d %d\n", wb_motor_get_type(arm), wb_motor_get_type(finger));
  printf("node_type %d\n", wb_device_get_node_type(finger) == WB_NODE_LINEAR_MOTOR);
  printf("sensor %s\n", wb_device_get_name(wb_motor_get_position_sensor(arm)));
  wb_robot_step(32);
  wb_motor_set_position(arm, 5.0);     /* beyond the soft limit: 2.68 */
  wb_motor_set_velocity(wheel, -20.0); /* clamped to -10.1523 */
  wb_robot_step(32);
  printf("target %g\n", wb_motor_get_target_position(arm));
  printf("velocity %g\n", wb_motor_get_velocity(wheel));
  return 0;
}

static void print3(const char *key, const double *v) {
  printf("%s %g %g %g\n", key, v[0], v[1], v[2]);
}

static int run_sensors(void) {
  WbDeviceTag sensor = wb_robot_get_device("arm_1_joint_sensor");
  WbDeviceTag compass = wb_robot_get_device("compass");
  WbDeviceTag gps = wb_robot_get_device("gps");
  wb_position_sensor_enable(sensor, 64);
  wb_compass_enable(compass, 32);
  wb_gps_enable(gps, 32);
  wb_keyboard_enable(32);
  printf("before %d %d %d\n", isnan(wb_position_sensor_get_value(sensor)),
         isnan(wb_compass_get_values(compass)[0]), isnan(wb_gps_get_speed(gps)));
  wb_robot_step(32);
  printf("after1 %d %g\n", isnan(wb_position_sensor_get_value(sensor)), wb_robot_get_time());
  print3("compass", wb_compass_get_values(compass));
  print3("gps", wb_gps_get_values(gps));
  printf("speed %g\n", wb_gps_get_speed(gps));
  wb_robot_step(32);
  printf("position %.6f\n", wb_position_sensor_get_value(sensor));
  printf("period %d\n", wb_position_sensor_get_sampling_period(sensor));
  printf("key %d\n", wb_keyboard_get_key());
  return 0;
}

static int run_lidar(void) {
  WbDeviceTag lidar = wb_robot_get_device("Hokuyo URG-04LX-UG01");
  wb_lidar_enable(lidar, 32);
  wb_lidar_enable_point_cloud(lidar);
  printf("before %d\n", wb_lidar_get_range_image(lidar) == NULL);
  wb_robot_step(32);
  const float *ranges = wb_lidar_get_range_image(lidar);
  const int width = wb_lidar_get_horizontal_resolution(lidar);
  printf("width %d layers %d points %d\n", width, wb_lidar_get_number_of_layers(lidar),
         wb_lidar_get_number_of_points(lidar));
  printf("fov %g range %g %g\n", wb_lidar_get_fov(lidar), wb_lidar_get_min_range(lidar),
         wb_lidar_get_max_range(lidar));
  printf("ranges %.4f %.4f %d\n", ranges[0], ranges[100], isinf(ranges[9]));
  const WbLidarPoint *cloud = wb_lidar_get_point_cloud(lidar);
  printf("first %.5f %.5f %.5f %d\n", cloud[0].x, cloud[0].y, cloud[0].z, cloud[0].layer_id);
  printf("middle %.5f %.5f\n", cloud[width / 2].x, cloud[width / 2].y);
  printf("last %.5f %.5f\n", cloud[width - 1].x, cloud[width - 1].y);
  return 0;
}

static int run_camera(void) {
  WbDeviceTag camera = wb_robot_get_device("camera");
  wb_camera_enable(camera, 32);
  wb_camera_recognition_enable(camera, 32);
  printf("before %d\n", wb_camera_get_image(camera) == NULL);
  wb_robot_step(32);
  const unsigned char *image = wb_camera_get_image(camera);
  const int width = wb_camera_get_width(camera);
  printf("size %d %d fov %g\n", width, wb_camera_get_height(camera), wb_camera_get_fov(camera));
  printf("rgb %d %d %d gray %d\n", wb_camera_image_get_red(image, width, 3, 5),
         wb_camera_image_get_green(image, width, 3, 5),
         wb_camera_image_get_blue(image, width, 3, 5),
         wb_camera_image_get_gray(image, width, 3, 5));
  printf("recognition %d %d\n", wb_camera_has_recognition(camera),
         wb_camera_recognition_get_number_of_objects(camera));
  const WbCameraRecognitionObject *objects = wb_camera_recognition_get_objects(camera);
  printf("object %d %s %g %d\n", objects[0].id, objects[0].model, objects[0].position[0],
         objects[0].position_on_image[0]);
  return 0;
}

static int run_display(void) {
  WbDeviceTag display = wb_robot_get_device("display");
  printf("size %d %d\n", wb_display_get_width(display), wb_display_get_height(display));
  wb_display_set_color(display, 0xff0000);
  wb_display_draw_pixel(display, 10, 20);
  wb_display_set_color(display, 0x00ff00);
  wb_display_fill_rectangle(display, 100, 100, 3, 2);
  wb_display_set_color(display, 0x0000ff);
  wb_display_draw_line(display, 0, 50, 9, 50);
  wb_display_draw_text(display, "1", 200, 200);
  wb_display_set_color(display, 0xffffff);
  wb_display_set_opacity(display, 0.5);
  wb_display_draw_pixel(display, 10, 20);   /* half red, half white */
  wb_display_draw_pixel(display, 999, 999); /* clipped */
  wb_robot_step(32);
  return 0;
}

static int run_custom(void) {
  printf("custom %s\n", wb_robot_get_custom_data());
  printf("name %s\n", wb_robot_get_name());
  printf("basic %g\n", wb_robot_get_basic_time_step());
  printf("devices %d %s %d\n", wb_robot_get_number_of_devices(),
         wb_device_get_name(wb_robot_get_device_by_index(0)),
         wb_robot_get_device_by_index(wb_robot_get_number_of_devices()));
  printf("lidar_type %d\n",
         wb_device_get_node_type(wb_robot_get_device("Hokuyo URG-04LX-UG01")) == WB_NODE_LIDAR);
  wb_robot_set_custom_data("pose 1.5 -2 0.25");
  wb_robot_step(32);
  return 0;
}

int main(int argc, char **argv) {
  wb_robot_init();
  const char *mode = argc > 1 ? argv[1] : "steps";
  int status = 0;
  if (strcmp(mode, "steps") == 0)
    status = run_steps();
  else if (strcmp(mode, "unknown") == 0)
    wb_robot_get_device("no_such_device");
  else if (strcmp(mode, "supervisor") == 0)
    wb_supervisor_node_get_self();
  else if (strcmp(mode, "motors") == 0)
    status = run_motors();
  else if (strcmp(mode, "sensors") == 0)
    status = run_sensors();
  else if (strcmp(mode, "lidar") == 0)
    status = run_lidar();
  else if (strcmp(mode, "camera") == 0)
    status = run_camera();
  else if (strcmp(mode, "display") == 0)
    status = run_display();
  else if (strcmp(mode, "custom") == 0)
    status = run_custom();
  wb_robot_cleanup();
  return status;
}
