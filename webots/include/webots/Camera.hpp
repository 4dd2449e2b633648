// Webots' C++ controller API for aislebench: webots::Camera (BGRA image, NULL before the first
// sample) and CameraRecognitionObject.
#pragma once

#include <webots/camera.h>

#include <webots/Device.hpp>

namespace webots {

typedef WbCameraRecognitionObject CameraRecognitionObject;

class Camera : public Device {
 public:
  explicit Camera(const std::string &name) : Device(name) {}
  explicit Camera(WbDeviceTag tag) : Device(tag) {}

  virtual void enable(int samplingPeriod) { wb_camera_enable(getTag(), samplingPeriod); }
  virtual void disable() { wb_camera_disable(getTag()); }
  int getSamplingPeriod() const { return wb_camera_get_sampling_period(getTag()); }
  const unsigned char *getImage() const { return wb_camera_get_image(getTag()); }
  int getWidth() const { return wb_camera_get_width(getTag()); }
  int getHeight() const { return wb_camera_get_height(getTag()); }
  double getFov() const { return wb_camera_get_fov(getTag()); }

  static unsigned char imageGetRed(const unsigned char *image, int width, int x, int y) {
    return wb_camera_image_get_red(image, width, x, y);
  }
  static unsigned char imageGetGreen(const unsigned char *image, int width, int x, int y) {
    return wb_camera_image_get_green(image, width, x, y);
  }
  static unsigned char imageGetBlue(const unsigned char *image, int width, int x, int y) {
    return wb_camera_image_get_blue(image, width, x, y);
  }
  static unsigned char imageGetGray(const unsigned char *image, int width, int x, int y) {
    return wb_camera_image_get_gray(image, width, x, y);
  }
  static unsigned char imageGetGrey(const unsigned char *image, int width, int x, int y) {
    return wb_camera_image_get_gray(image, width, x, y);
  }

  bool hasRecognition() const { return wb_camera_has_recognition(getTag()); }
  void recognitionEnable(int samplingPeriod) {
    wb_camera_recognition_enable(getTag(), samplingPeriod);
  }
  void recognitionDisable() { wb_camera_recognition_disable(getTag()); }
  int getRecognitionSamplingPeriod() const {
    return wb_camera_recognition_get_sampling_period(getTag());
  }
  int getRecognitionNumberOfObjects() const {
    return wb_camera_recognition_get_number_of_objects(getTag());
  }
  const CameraRecognitionObject *getRecognitionObjects() const {
    return wb_camera_recognition_get_objects(getTag());
  }
};

}  // namespace webots
