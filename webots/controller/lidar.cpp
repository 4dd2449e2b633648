// Webots' wb_lidar_* functions: the range image as the episode wrote it (left to right, first
// layer to last, +inf for no return) and the point cloud computed here from it. Beam angles as
// Webots' fixed lidar defines them: column j of W looks at azimuth fov/2 - (j + 0.5) fov/W
// (left of forward is positive), layer i of L at elevation vfov/2 - i vfov/(L - 1) (0 for one
// layer); a point is r (cos el cos az, cos el sin az, sin el) in the lidar's frame (x forward,
// y left, z up); its time is the sample's simulated time.
#include "webots/lidar.h"

#include <cmath>
#include <cstddef>
#include <cstdio>

#include "webots/controller/client.hpp"

namespace {

const abwb_device* lidar(WbDeviceTag tag, const char* function) {
  return abwb::device_of(tag, ABWB_LIDAR, function);
}

const float* ranges(WbDeviceTag tag, const abwb_device& d, const char* function) {
  if (abwb::command_of(tag).sampling_period_ms <= 0) {
    std::fprintf(stderr,
                 "Warning: %s() called for a disabled device! Please use: "
                 "wb_lidar_enable().\n",
                 function);
    return nullptr;
  }
  if (!abwb::has_sample(tag)) return nullptr;
  return reinterpret_cast<const float*>(abwb::bulk_of(d));
}

const WbLidarPoint* cloud(WbDeviceTag tag, const abwb_device& d, const char* function) {
  abwb::DeviceCache& cache = abwb::cache_of(tag);
  if (!cache.point_cloud_enabled) {
    std::fprintf(stderr,
                 "Warning: %s() called for a lidar with the point cloud disabled! "
                 "Please use: wb_lidar_enable_point_cloud().\n",
                 function);
    return nullptr;
  }
  const float* image = ranges(tag, d, function);
  if (image == nullptr) return nullptr;
  const double sample_time_s = abwb::reading_of(tag).sample_time_s;
  if (cache.cloud_sample_time_s == sample_time_s && !cache.cloud.empty()) {
    return cache.cloud.data();
  }
  const int width = d.horizontal_resolution;
  const int layers = d.number_of_layers;
  cache.cloud.resize(static_cast<size_t>(width) * static_cast<size_t>(layers));
  for (int i = 0; i < layers; ++i) {
    const double elevation =
        layers > 1 ? d.vertical_fov / 2.0 - i * d.vertical_fov / (layers - 1) : 0.0;
    for (int j = 0; j < width; ++j) {
      const double azimuth = d.fov / 2.0 - (j + 0.5) * d.fov / width;
      const size_t k = static_cast<size_t>(i) * static_cast<size_t>(width) + static_cast<size_t>(j);
      const double r = image[k];
      WbLidarPoint& p = cache.cloud[k];
      p.x = static_cast<float>(r * std::cos(elevation) * std::cos(azimuth));
      p.y = static_cast<float>(r * std::cos(elevation) * std::sin(azimuth));
      p.z = static_cast<float>(r * std::sin(elevation));
      p.layer_id = i;
      p.time = static_cast<float>(sample_time_s);
    }
  }
  cache.cloud_sample_time_s = sample_time_s;
  return cache.cloud.data();
}

bool layer_ok(const abwb_device& d, int layer, const char* function) {
  if (layer < 0 || layer >= d.number_of_layers) {
    std::fprintf(stderr, "Error: %s() called with an invalid 'layer' argument (%d).\n", function,
                 layer);
    return false;
  }
  return true;
}

}  // namespace

extern "C" {

void wb_lidar_enable(WbDeviceTag tag, int sampling_period) {
  if (lidar(tag, __func__) == nullptr) return;
  abwb::command_of(tag).sampling_period_ms = sampling_period > 0 ? sampling_period : 0;
}

void wb_lidar_disable(WbDeviceTag tag) {
  if (lidar(tag, __func__) != nullptr) abwb::command_of(tag).sampling_period_ms = 0;
}

int wb_lidar_get_sampling_period(WbDeviceTag tag) {
  return lidar(tag, __func__) ? abwb::command_of(tag).sampling_period_ms : 0;
}

void wb_lidar_enable_point_cloud(WbDeviceTag tag) {
  if (lidar(tag, __func__) != nullptr) abwb::cache_of(tag).point_cloud_enabled = true;
}

void wb_lidar_disable_point_cloud(WbDeviceTag tag) {
  if (lidar(tag, __func__) != nullptr) abwb::cache_of(tag).point_cloud_enabled = false;
}

bool wb_lidar_is_point_cloud_enabled(WbDeviceTag tag) {
  return lidar(tag, __func__) != nullptr && abwb::cache_of(tag).point_cloud_enabled;
}

const float* wb_lidar_get_range_image(WbDeviceTag tag) {
  const abwb_device* d = lidar(tag, __func__);
  return d ? ranges(tag, *d, __func__) : nullptr;
}

const float* wb_lidar_get_layer_range_image(WbDeviceTag tag, int layer) {
  const abwb_device* d = lidar(tag, __func__);
  if (d == nullptr || !layer_ok(*d, layer, __func__)) return nullptr;
  const float* image = ranges(tag, *d, __func__);
  return image ? image + static_cast<ptrdiff_t>(layer) * d->horizontal_resolution : nullptr;
}

const WbLidarPoint* wb_lidar_get_point_cloud(WbDeviceTag tag) {
  const abwb_device* d = lidar(tag, __func__);
  return d ? cloud(tag, *d, __func__) : nullptr;
}

const WbLidarPoint* wb_lidar_get_layer_point_cloud(WbDeviceTag tag, int layer) {
  const abwb_device* d = lidar(tag, __func__);
  if (d == nullptr || !layer_ok(*d, layer, __func__)) return nullptr;
  const WbLidarPoint* points = cloud(tag, *d, __func__);
  return points ? points + static_cast<ptrdiff_t>(layer) * d->horizontal_resolution : nullptr;
}

int wb_lidar_get_number_of_points(WbDeviceTag tag) {
  const abwb_device* d = lidar(tag, __func__);
  return d ? d->horizontal_resolution * d->number_of_layers : 0;
}

int wb_lidar_get_horizontal_resolution(WbDeviceTag tag) {
  const abwb_device* d = lidar(tag, __func__);
  return d ? d->horizontal_resolution : 0;
}

int wb_lidar_get_number_of_layers(WbDeviceTag tag) {
  const abwb_device* d = lidar(tag, __func__);
  return d ? d->number_of_layers : 0;
}

double wb_lidar_get_fov(WbDeviceTag tag) {
  const abwb_device* d = lidar(tag, __func__);
  return d ? d->fov : NAN;
}

double wb_lidar_get_vertical_fov(WbDeviceTag tag) {
  const abwb_device* d = lidar(tag, __func__);
  return d ? d->vertical_fov : NAN;
}

double wb_lidar_get_min_range(WbDeviceTag tag) {
  const abwb_device* d = lidar(tag, __func__);
  return d ? d->min_range : NAN;
}

double wb_lidar_get_max_range(WbDeviceTag tag) {
  const abwb_device* d = lidar(tag, __func__);
  return d ? d->max_range : NAN;
}

// A fixed-head lidar: its frequency is the one the device has, min = max = current.
double wb_lidar_get_frequency(WbDeviceTag tag) {
  const abwb_device* d = lidar(tag, __func__);
  return d ? d->frequency : NAN;
}

double wb_lidar_get_min_frequency(WbDeviceTag tag) { return wb_lidar_get_frequency(tag); }

double wb_lidar_get_max_frequency(WbDeviceTag tag) { return wb_lidar_get_frequency(tag); }

}  // extern "C"
