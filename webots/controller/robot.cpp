// Webots' wb_robot_* and wb_device_* functions over the channel: the step, the simulated time,
// the robot's name, model and custom data, and finding devices by name or index.
#include "webots/robot.h"

#include <cstdio>
#include <cstring>
#include <string>

#include "webots/controller/client.hpp"
#include "webots/device.h"

using abwb::client;

extern "C" {

void wb_robot_init(void) { client(); }

void wb_robot_cleanup(void) { std::fflush(stdout); }

int wb_robot_step(int duration) {
  if (duration < 0) {
    std::fprintf(stderr, "Error: wb_robot_step() called with a negative duration (%d).\n",
                 duration);
    duration = 0;
  }
  return abwb::step(duration);
}

double wb_robot_get_time(void) { return client().region->time_s; }

double wb_robot_get_basic_time_step(void) { return client().region->basic_time_step_ms; }

const char* wb_robot_get_name(void) { return client().region->robot_name; }

const char* wb_robot_get_model(void) { return client().region->robot_model; }

const char* wb_robot_get_custom_data(void) { return client().region->custom_data; }

void wb_robot_set_custom_data(const char* data) {
  if (data == nullptr) {
    std::fprintf(stderr, "Error: wb_robot_set_custom_data() called with a NULL argument.\n");
    return;
  }
  char* target = client().region->custom_data;
  const size_t length = std::strlen(data);
  if (length >= ABWB_CUSTOM_DATA_BYTES) {
    std::fprintf(stderr,
                 "Warning: wb_robot_set_custom_data(): the data (%zu bytes) is cut to %d bytes.\n",
                 length, ABWB_CUSTOM_DATA_BYTES - 1);
  }
  const size_t kept = length < ABWB_CUSTOM_DATA_BYTES ? length : ABWB_CUSTOM_DATA_BYTES - 1;
  std::memmove(target, data, kept);
  target[kept] = '\0';
}

bool wb_robot_get_supervisor(void) { return false; }

WbDeviceTag wb_robot_get_device(const char* name) {
  const abwb_region* r = client().region;
  if (name != nullptr) {
    for (int i = 0; i < r->device_count; ++i) {
      if (std::strncmp(r->devices[i].name, name, ABWB_NAME_BYTES) == 0) {
        return static_cast<WbDeviceTag>(i + 1);
      }
    }
  }
  abwb::fail(std::string("the robot has no device named '") + (name ? name : "(null)") + "'");
}

int wb_robot_get_number_of_devices(void) { return client().region->device_count; }

WbDeviceTag wb_robot_get_device_by_index(int index) {
  if (index < 0 || index >= client().region->device_count) {
    std::fprintf(stderr, "Error: wb_robot_get_device_by_index(): index %d out of range.\n", index);
    return 0;
  }
  return static_cast<WbDeviceTag>(index + 1);
}

const char* wb_device_get_name(WbDeviceTag tag) {
  const abwb_region* r = client().region;
  const int i = abwb::index_of(tag);
  if (i < 0 || i >= r->device_count) {
    std::fprintf(stderr, "Error: wb_device_get_name(): invalid device tag.\n");
    return nullptr;
  }
  return r->devices[i].name;
}

WbNodeType wb_device_get_node_type(WbDeviceTag tag) {
  const abwb_region* r = client().region;
  const int i = abwb::index_of(tag);
  if (i < 0 || i >= r->device_count) {
    std::fprintf(stderr, "Error: wb_device_get_node_type(): invalid device tag.\n");
    return WB_NODE_NO_NODE;
  }
  switch (r->devices[i].type) {
    case ABWB_MOTOR:
      return r->devices[i].linear ? WB_NODE_LINEAR_MOTOR : WB_NODE_ROTATIONAL_MOTOR;
    case ABWB_POSITION_SENSOR:
      return WB_NODE_POSITION_SENSOR;
    case ABWB_LIDAR:
      return WB_NODE_LIDAR;
    case ABWB_CAMERA:
      return WB_NODE_CAMERA;
    case ABWB_COMPASS:
      return WB_NODE_COMPASS;
    case ABWB_GPS:
      return WB_NODE_GPS;
    case ABWB_DISPLAY:
      return WB_NODE_DISPLAY;
    default:
      return WB_NODE_NO_NODE;
  }
}

}  // extern "C"
