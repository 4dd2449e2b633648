// The head camera's target detector, a component a user may replace (perception.detector,
// perception.params): from one camera frame to the target blobs in it, in image coordinates.
// The built-in stack back-projects each blob onto the shelf boards it knows and fuses the
// sightings into its block map. The built-ins: "rgb_box" (the reference project's fixed RGB
// box) and "hsv" (hue, saturation and value thresholds with a closing).
#pragma once

#include <vector>

#include "robot/api/camera_image.hpp"
#include "robot/api/camera_params.hpp"
#include "robot/api/component_params.hpp"

namespace ab {

// A box of whole pixels: columns x .. x + width - 1, rows y .. y + height - 1.
struct PixelBox {
  int x = 0, y = 0, width = 0, height = 0;
};

struct Blob {
  double u_px = 0.0;  // centroid, image coordinates (pixel centres at +0.5)
  double v_px = 0.0;
  int pixels = 0;
  PixelBox box;  // bounding box
};

class BlockDetector {
 public:
  virtual ~BlockDetector() = default;
  virtual std::vector<Blob> detect(const CameraImage& frame) = 0;
};

// What a detector is made from: the camera's intrinsics and its own parameters
// (perception.params). The built-in stack adds the rest of its perception section to them as
// settings (robot/perception/perception_params.hpp), which the built-in detectors read.
struct BlockDetectorContext {
  const CameraParams& camera;
  const ComponentParams& params;
};

}  // namespace ab
