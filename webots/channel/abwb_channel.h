/* The lockstep channel between an episode and the Webots controller process it runs: one shared
 * memory region laid out as `abwb_region` below, followed by the devices' bulk data (lidar ranges,
 * camera pixels, recognised objects, display pixels). The episode creates it (a memfd), fills in
 * the robot's devices and hands it to the controller as file descriptor ABWB_CHANNEL_FD, named
 * in the environment variable ABWB_CHANNEL_ENV; the controller's libController maps it.
 *
 * One step, as Webots' wb_robot_step(duration) is one exchange:
 *   controller: writes its commands (abwb_command per device, custom data), sets request and
 *               step_ms, then increments client_seq (release) and futex-wakes it;
 *   episode:    waits for client_seq to change (acquire), applies the commands, simulates
 *               step_ms (rounded up to whole basic time steps), writes the readings that fell
 *               due (abwb_reading, bulk data) and time_s, sets ended once the episode is over,
 *               then increments server_seq (release) and futex-wakes it;
 *   controller: waits for server_seq to change (acquire) and returns from step: -1 when ended.
 * Nothing else writes the region while the other side owns it, so both sides see the same bytes
 * at the same simulated time whatever the machine is doing: runs are deterministic.
 * Shared by C (the controller library) and C++ (the episode); fixed-width types only, every
 * double 8-byte aligned. */
#ifndef AISLEBENCH_WEBOTS_CHANNEL_H
#define AISLEBENCH_WEBOTS_CHANNEL_H

#include <stdint.h>

#define ABWB_MAGIC 0x42574241u /* "ABWB" little-endian */
#define ABWB_VERSION 1
#define ABWB_CHANNEL_ENV "AISLEBENCH_WEBOTS_CHANNEL" /* its value: the descriptor, "3" */
#define ABWB_CHANNEL_FD 3
#define ABWB_NAME_BYTES 64
#define ABWB_MAX_DEVICES 96
#define ABWB_CUSTOM_DATA_BYTES 4096
#define ABWB_MESSAGE_BYTES 1024
#define ABWB_MAX_RECOGNIZED 64 /* objects a recognition sample lists at most */
#define ABWB_MAX_COLORS 4

enum abwb_device_type {
  ABWB_MOTOR = 1,
  ABWB_POSITION_SENSOR = 2,
  ABWB_LIDAR = 3,
  ABWB_CAMERA = 4,
  ABWB_COMPASS = 5,
  ABWB_GPS = 6,
  ABWB_DISPLAY = 7
};

enum abwb_request {
  ABWB_REQUEST_NONE = 0,
  ABWB_REQUEST_STEP = 1, /* advance step_ms with the commands given */
  ABWB_REQUEST_FAIL = 2  /* the controller cannot go on: `message` says why (an unknown device,
                            Supervisor, a function outside the supported subset); it exits next */
};

/* What the robot's device is, fixed for the episode (written by the episode before the
 * controller starts). Fields that do not apply to a device's type are zero. */
typedef struct {
  char name[ABWB_NAME_BYTES]; /* the Webots device name, e.g. "arm_1_joint" */
  int32_t type;               /* abwb_device_type */
  int32_t linked;  /* a motor: index of its position sensor; a position sensor: its motor's;
                      -1: none */
  /* motor and position sensor */
  int32_t linear; /* 1: a linear joint (metres), 0: rotational (radians) */
  int32_t reserved0;
  double min_position; /* both 0: no limit (Webots' convention) */
  double max_position;
  double max_velocity;     /* rad/s or m/s */
  double max_acceleration; /* -1: unlimited */
  double max_torque;       /* N·m or N (maxTorque / maxForce) */
  /* lidar */
  int32_t horizontal_resolution;
  int32_t number_of_layers;
  double fov;          /* rad */
  double vertical_fov; /* rad */
  double min_range;    /* m */
  double max_range;    /* m */
  double frequency;    /* Hz: sweeps per second at most */
  /* camera and display */
  int32_t width;
  int32_t height;
  double camera_fov;       /* rad, horizontal */
  int32_t has_recognition; /* the camera has a Recognition node */
  int32_t reserved1;
  /* where the device's bulk data sits, as a byte offset from the region's start, and its size:
   * lidar: float ranges [layers][horizontal_resolution] (Webots' order, +inf for no return);
   * camera: BGRA bytes [height][width][4] then ABWB_MAX_RECOGNIZED abwb_recognized;
   * display: RGBA bytes [height][width][4], written by the controller. */
  uint64_t data_offset;
  uint64_t data_bytes;
} abwb_device;

/* What the controller asks of a device this step. Holds until changed (the last value written
 * before a step wins). */
typedef struct {
  int32_t sampling_period_ms;    /* sensors (position sensor, lidar, camera, compass, GPS):
                                    0 disabled */
  int32_t recognition_period_ms; /* camera with a Recognition node: 0 disabled */
  double target_position;        /* motor: +inf or -inf = velocity control */
  double velocity;     /* motor: the speed limit in position control, the speed in velocity
                          control (may be negative there); initially max_velocity */
  double acceleration; /* motor: -1 unlimited */
} abwb_command;

/* One object a camera's Recognition node sees (Webots' WbCameraRecognitionObject). */
typedef struct {
  int32_t id;
  int32_t number_of_colors;
  double position[3];    /* object centre in the camera frame, m */
  double orientation[4]; /* axis-angle in the camera frame */
  double size[2];        /* m */
  int32_t position_on_image[2];
  int32_t size_on_image[2];
  double colors[3 * ABWB_MAX_COLORS];
  char model[ABWB_NAME_BYTES];
} abwb_recognized;

/* What a device last read (written by the episode when a sample falls due). */
typedef struct {
  double sample_time_s; /* when the value was sampled; NaN before the first sample */
  double values[3];     /* position sensor: [0]; compass: north vector; GPS: position (m) */
  double speed;         /* GPS: m/s */
  int32_t recognized_count; /* camera: objects in the recognition sample */
  int32_t reserved;
} abwb_reading;

typedef struct {
  uint32_t magic;   /* ABWB_MAGIC */
  uint32_t version; /* ABWB_VERSION */
  uint64_t region_bytes;
  /* the lockstep, see above; futex words, 4-byte aligned */
  uint32_t client_seq;
  uint32_t server_seq;
  int32_t request; /* abwb_request */
  int32_t step_ms;
  int32_t ended; /* the episode is over: wb_robot_step returns -1 */
  int32_t keyboard_period_ms;
  double basic_time_step_ms; /* WorldInfo.basicTimeStep */
  double time_s;             /* simulated time of the readings */
  char robot_name[ABWB_NAME_BYTES];
  char robot_model[ABWB_NAME_BYTES];
  char custom_data[ABWB_CUSTOM_DATA_BYTES]; /* the robot's customData, both ways, NUL-ended */
  char message[ABWB_MESSAGE_BYTES];         /* with ABWB_REQUEST_FAIL: why, NUL-ended */
  int32_t device_count;
  int32_t reserved;
  abwb_device devices[ABWB_MAX_DEVICES];
  abwb_command commands[ABWB_MAX_DEVICES];
  abwb_reading readings[ABWB_MAX_DEVICES];
} abwb_region;

#endif /* AISLEBENCH_WEBOTS_CHANNEL_H */
