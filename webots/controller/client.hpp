// The controller's side of the lockstep channel (webots/channel/abwb_channel.h): the mapped
// region, the step exchange, failing the episode with a message, and the device-tag checks the
// wb_* functions share. A controller process holds exactly one channel, so the library keeps
// one Client for the process (the one state Webots' own libController keeps per process too).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "webots/camera_recognition_object.h"
#include "webots/channel/abwb_channel.h"
#include "webots/lidar.h"

namespace abwb {

// What the library computes from a device's readings (point clouds, recognition objects) and
// keeps for the controller until the next sample, plus the display's pen.
struct DeviceCache {
  bool point_cloud_enabled = false;
  double cloud_sample_time_s = -1.0;  // the sample the cloud was computed from
  std::vector<WbLidarPoint> cloud;
  double objects_sample_time_s = -1.0;
  std::vector<WbCameraRecognitionObject> objects;
  std::vector<std::string> object_models;
  std::vector<std::vector<double>> object_colors;
  double compass_values[3] = {0, 0, 0};
  double gps_values[3] = {0, 0, 0};
  double gps_speed_vector[3] = {0, 0, 0};
  uint8_t pen_rgb[3] = {255, 255, 255};  // Webots' display pen starts white
  double pen_alpha = 1.0;
  double pen_opacity = 1.0;
};

struct Client {
  abwb_region* region = nullptr;
  int parent_pid = 0;
  int spins = 0;  // pauses before sleeping on the futex (none when the process has one core)
  bool ended = false;
  std::vector<DeviceCache> caches;
};

// The process's channel, mapped on first use (exit(1) with a message when the process was not
// started by aislebench).
Client& client();

// One lockstep exchange: 0, or -1 once the episode is over (and on every later call).
int step(int duration_ms);

// Tell the episode why the controller cannot go on (it becomes the row's message), say it on
// stderr, and exit(1).
[[noreturn]] void fail(const std::string& message);

// The device behind `tag` when it is one of `type`, else nullptr after Webots' "invalid device
// tag" error on stderr naming `function`.
const abwb_device* device_of(WbDeviceTag tag, int type, const char* function);
int index_of(WbDeviceTag tag);  // tag - 1
abwb_command& command_of(WbDeviceTag tag);
const abwb_reading& reading_of(WbDeviceTag tag);
DeviceCache& cache_of(WbDeviceTag tag);
// The device's bulk data as a pointer into the region.
uint8_t* bulk_of(const abwb_device& device);
// True when a sample has been taken (its time is not NaN) and the sensor is enabled.
bool has_sample(WbDeviceTag tag);

}  // namespace abwb
