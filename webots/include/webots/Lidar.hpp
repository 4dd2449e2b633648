// Webots' C++ controller API for aislebench: webots::Lidar and LidarPoint (range image left to
// right, first layer to last, inf for no return; points in the lidar's frame).
#pragma once

#include <webots/lidar.h>

#include <webots/Device.hpp>

namespace webots {

typedef WbLidarPoint LidarPoint;

class Lidar : public Device {
 public:
  explicit Lidar(const std::string &name) : Device(name) {}
  explicit Lidar(WbDeviceTag tag) : Device(tag) {}

  virtual void enable(int samplingPeriod) { wb_lidar_enable(getTag(), samplingPeriod); }
  virtual void disable() { wb_lidar_disable(getTag()); }
  int getSamplingPeriod() const { return wb_lidar_get_sampling_period(getTag()); }
  void enablePointCloud() { wb_lidar_enable_point_cloud(getTag()); }
  void disablePointCloud() { wb_lidar_disable_point_cloud(getTag()); }
  bool isPointCloudEnabled() const { return wb_lidar_is_point_cloud_enabled(getTag()); }
  const float *getRangeImage() const { return wb_lidar_get_range_image(getTag()); }
  const float *getLayerRangeImage(int layer) const {
    return wb_lidar_get_layer_range_image(getTag(), layer);
  }
  const LidarPoint *getPointCloud() const { return wb_lidar_get_point_cloud(getTag()); }
  const LidarPoint *getLayerPointCloud(int layer) const {
    return wb_lidar_get_layer_point_cloud(getTag(), layer);
  }
  int getNumberOfPoints() const { return wb_lidar_get_number_of_points(getTag()); }
  int getHorizontalResolution() const { return wb_lidar_get_horizontal_resolution(getTag()); }
  int getNumberOfLayers() const { return wb_lidar_get_number_of_layers(getTag()); }
  double getFov() const { return wb_lidar_get_fov(getTag()); }
  double getVerticalFov() const { return wb_lidar_get_vertical_fov(getTag()); }
  double getMinRange() const { return wb_lidar_get_min_range(getTag()); }
  double getMaxRange() const { return wb_lidar_get_max_range(getTag()); }
  double getFrequency() const { return wb_lidar_get_frequency(getTag()); }
  double getMinFrequency() const { return wb_lidar_get_min_frequency(getTag()); }
  double getMaxFrequency() const { return wb_lidar_get_max_frequency(getTag()); }
};

}  // namespace webots
