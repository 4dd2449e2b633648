// Webots' wb_camera_* functions: the BGRA image as the episode wrote it (NULL before the first
// sample) and the Recognition node's objects, which the episode reads from the simulator as
// Webots' Recognition does (objects in view with a recognitionColors field).
#include "webots/camera.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "webots/controller/client.hpp"

namespace {

const abwb_device* camera(WbDeviceTag tag, const char* function) {
  return abwb::device_of(tag, ABWB_CAMERA, function);
}

const abwb_device* recognizing_camera(WbDeviceTag tag, const char* function) {
  const abwb_device* d = camera(tag, function);
  if (d != nullptr && !d->has_recognition) {
    std::fprintf(stderr, "Error: %s(): the camera '%s' has no Recognition node.\n", function,
                 d->name);
    return nullptr;
  }
  return d;
}

size_t pixel(int width, int x, int y) {
  return 4u * (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
}

}  // namespace

extern "C" {

void wb_camera_enable(WbDeviceTag tag, int sampling_period) {
  if (camera(tag, __func__) == nullptr) return;
  abwb::command_of(tag).sampling_period_ms = sampling_period > 0 ? sampling_period : 0;
}

void wb_camera_disable(WbDeviceTag tag) {
  if (camera(tag, __func__) != nullptr) abwb::command_of(tag).sampling_period_ms = 0;
}

int wb_camera_get_sampling_period(WbDeviceTag tag) {
  return camera(tag, __func__) ? abwb::command_of(tag).sampling_period_ms : 0;
}

const unsigned char* wb_camera_get_image(WbDeviceTag tag) {
  const abwb_device* d = camera(tag, __func__);
  if (d == nullptr || !abwb::has_sample(tag)) return nullptr;
  return abwb::bulk_of(*d);
}

int wb_camera_get_width(WbDeviceTag tag) {
  const abwb_device* d = camera(tag, __func__);
  return d ? d->width : 0;
}

int wb_camera_get_height(WbDeviceTag tag) {
  const abwb_device* d = camera(tag, __func__);
  return d ? d->height : 0;
}

double wb_camera_get_fov(WbDeviceTag tag) {
  const abwb_device* d = camera(tag, __func__);
  return d ? d->camera_fov : NAN;
}

unsigned char wb_camera_image_get_red(const unsigned char* image, int width, int x, int y) {
  return image[pixel(width, x, y) + 2];
}

unsigned char wb_camera_image_get_green(const unsigned char* image, int width, int x, int y) {
  return image[pixel(width, x, y) + 1];
}

unsigned char wb_camera_image_get_blue(const unsigned char* image, int width, int x, int y) {
  return image[pixel(width, x, y)];
}

unsigned char wb_camera_image_get_gray(const unsigned char* image, int width, int x, int y) {
  const size_t p = pixel(width, x, y);
  return static_cast<unsigned char>((image[p] + image[p + 1] + image[p + 2]) / 3);
}

unsigned char wb_camera_image_get_grey(const unsigned char* image, int width, int x, int y) {
  return wb_camera_image_get_gray(image, width, x, y);
}

bool wb_camera_has_recognition(WbDeviceTag tag) {
  const abwb_device* d = camera(tag, __func__);
  return d != nullptr && d->has_recognition != 0;
}

void wb_camera_recognition_enable(WbDeviceTag tag, int sampling_period) {
  if (recognizing_camera(tag, __func__) == nullptr) return;
  abwb::command_of(tag).recognition_period_ms = sampling_period > 0 ? sampling_period : 0;
}

void wb_camera_recognition_disable(WbDeviceTag tag) {
  if (recognizing_camera(tag, __func__) != nullptr) {
    abwb::command_of(tag).recognition_period_ms = 0;
  }
}

int wb_camera_recognition_get_sampling_period(WbDeviceTag tag) {
  return recognizing_camera(tag, __func__) ? abwb::command_of(tag).recognition_period_ms : 0;
}

int wb_camera_recognition_get_number_of_objects(WbDeviceTag tag) {
  if (recognizing_camera(tag, __func__) == nullptr) return 0;
  if (abwb::command_of(tag).recognition_period_ms <= 0) return 0;
  const int count = abwb::reading_of(tag).recognized_count;
  return count < 0 ? 0 : (count > ABWB_MAX_RECOGNIZED ? ABWB_MAX_RECOGNIZED : count);
}

const WbCameraRecognitionObject* wb_camera_recognition_get_objects(WbDeviceTag tag) {
  const abwb_device* d = recognizing_camera(tag, __func__);
  if (d == nullptr) return nullptr;
  const int count = wb_camera_recognition_get_number_of_objects(tag);
  if (count == 0) return nullptr;
  abwb::DeviceCache& cache = abwb::cache_of(tag);
  const double sample_time_s = abwb::reading_of(tag).sample_time_s;
  if (cache.objects_sample_time_s == sample_time_s &&
      cache.objects.size() == static_cast<size_t>(count)) {
    return cache.objects.data();
  }
  const size_t image_bytes = 4u * static_cast<size_t>(d->width) * static_cast<size_t>(d->height);
  const auto* seen = reinterpret_cast<const abwb_recognized*>(abwb::bulk_of(*d) + image_bytes);
  cache.objects.assign(static_cast<size_t>(count), WbCameraRecognitionObject{});
  cache.object_models.assign(static_cast<size_t>(count), std::string());
  cache.object_colors.assign(static_cast<size_t>(count), std::vector<double>());
  for (size_t k = 0; k < static_cast<size_t>(count); ++k) {
    const abwb_recognized& in = seen[k];
    WbCameraRecognitionObject& out = cache.objects[k];
    out.id = in.id;
    std::memcpy(out.position, in.position, sizeof out.position);
    std::memcpy(out.orientation, in.orientation, sizeof out.orientation);
    std::memcpy(out.size, in.size, sizeof out.size);
    std::memcpy(out.position_on_image, in.position_on_image, sizeof out.position_on_image);
    std::memcpy(out.size_on_image, in.size_on_image, sizeof out.size_on_image);
    const int colors = in.number_of_colors < 0                 ? 0
                       : in.number_of_colors > ABWB_MAX_COLORS ? ABWB_MAX_COLORS
                                                               : in.number_of_colors;
    out.number_of_colors = colors;
    cache.object_colors[k].assign(in.colors, in.colors + 3 * colors);
    out.colors = cache.object_colors[k].data();
    cache.object_models[k].assign(in.model, strnlen(in.model, ABWB_NAME_BYTES));
    out.model = cache.object_models[k].data();
  }
  cache.objects_sample_time_s = sample_time_s;
  return cache.objects.data();
}

}  // extern "C"
