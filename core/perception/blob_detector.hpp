// Yellow-blob detectors on head-camera frames (OpenCV): the seed's RGB box and an HSV detector.
// Both return blobs as 4-connected components of a colour mask, in image coordinates.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/io/camera_image.hpp"
#include "core/robot/perception_params.hpp"

namespace ab {

struct Blob {
  double u_px = 0.0;  // centroid, image coordinates (pixel centres at +0.5)
  double v_px = 0.0;
  int pixels = 0;
  cv::Rect box;  // bounding box in pixel indices
};

// The seed's mask: 255 where R,G in [210,255] and B in [0,30] (cv::inRange), else 0.
cv::Mat seedMask(const CameraImage& image);
// The HSV mask: hue 54..66 degrees (yellow is 60), saturation >= 200/255, value >= 90/255, then a
// 3x3 morphological closing that fills single pixels knocked out by noise. Hue does not change
// with exposure, so darker or brighter frames still pass, while honey jars and amber bottles
// (hue 45..51 degrees) fail.
cv::Mat hsvMask(const CameraImage& image);

// 4-connected components of `mask` with at least `min_px` pixels, in label order (OpenCV's
// connectedComponentsWithStats scans rows top to bottom).
std::vector<Blob> maskBlobs(const cv::Mat& mask, int min_px);

// The detector chosen by params.detector, with params.min_blob_px.
std::vector<Blob> detectBlobs(const CameraImage& image, const PerceptionParams& params);

}  // namespace ab
