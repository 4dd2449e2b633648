// Yellow-blob detectors on head-camera frames (OpenCV): the reference project's RGB box
// ("rgb_box") and an HSV detector ("hsv"), registered as BlockDetector components. Both return
// blobs as 4-connected components of a colour mask, in image coordinates.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "robot/api/camera_image.hpp"
#include "robot/api/components.hpp"
#include "robot/perception/perception_params.hpp"

namespace ab {

// The reference project's mask: 255 where R,G in [210,255] and B in [0,30] (cv::inRange), else 0.
cv::Mat rgbBoxMask(const CameraImage& image);
// The HSV mask: hue 54..66 degrees (yellow is 60), saturation >= 200/255, value >= 90/255, then a
// 3x3 morphological closing that fills single pixels knocked out by noise. Hue does not change
// with exposure, so darker or brighter frames still pass, while honey jars and amber bottles
// (hue 45..51 degrees) fail.
cv::Mat hsvMask(const CameraImage& image);

// 4-connected components of `mask` with at least `min_px` pixels, in label order (OpenCV's
// connectedComponentsWithStats scans rows top to bottom).
std::vector<Blob> maskBlobs(const cv::Mat& mask, int min_px);

// A colour mask's components of at least perception.min_blob_px pixels.
class MaskDetector final : public BlockDetector {
 public:
  using Mask = cv::Mat (*)(const CameraImage&);
  MaskDetector(Mask mask, int min_px) : mask_(mask), min_px_(min_px) {}
  std::vector<Blob> detect(const CameraImage& frame) override {
    return maskBlobs(mask_(frame), min_px_);
  }

 private:
  Mask mask_;
  int min_px_;
};

// rgb_box and hsv, for the built-in registry (robot/stack/builtin_components.cpp).
void addBuiltinDetectors(DetectorTable& table);

// The built-in detector params.detector, made for this one frame (tools and tests); throws
// std::invalid_argument for another name.
std::vector<Blob> detectBlobs(const CameraImage& image, const PerceptionParams& params);

}  // namespace ab
