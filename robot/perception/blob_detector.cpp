// Colour masks and connected components with OpenCV; see blob_detector.hpp.
#include "robot/perception/blob_detector.hpp"

#include <opencv2/imgproc.hpp>

#include <memory>
#include <stdexcept>
#include <string>

namespace ab {
namespace {

// A view of the frame's bytes as an RGB matrix (no copy).
cv::Mat rgbView(const CameraImage& image) {
  return cv::Mat(image.height_px, image.width_px, CV_8UC3,
                 const_cast<std::uint8_t*>(image.rgb.data()));
}

}  // namespace

cv::Mat rgbBoxMask(const CameraImage& image) {
  cv::Mat mask;
  cv::inRange(rgbView(image), cv::Scalar(210, 210, 0), cv::Scalar(255, 255, 30), mask);
  return mask;
}

cv::Mat hsvMask(const CameraImage& image) {
  cv::Mat hsv, mask;
  cv::cvtColor(rgbView(image), hsv, cv::COLOR_RGB2HSV);  // 8-bit: H in 0..180 (degrees / 2)
  cv::inRange(hsv, cv::Scalar(27, 200, 90), cv::Scalar(33, 255, 255), mask);
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  return mask;
}

std::vector<Blob> maskBlobs(const cv::Mat& mask, int min_px) {
  std::vector<Blob> blobs;
  // Labelling only the bounding rectangle of the mask's pixels gives the same components; OpenCV
  // 4.6's statistics pass costs ~6 ns per pixel, so this is most of the detector's speed.
  const cv::Rect roi = cv::boundingRect(mask);
  if (roi.area() == 0) return blobs;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask(roi), labels, stats, centroids, 4, CV_32S);
  for (int i = 1; i < n; ++i) {  // label 0 is the background
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < min_px) continue;
    Blob b;
    // OpenCV's centroid is the mean pixel index; pixel centres sit half a pixel further.
    b.u_px = roi.x + centroids.at<double>(i, 0) + 0.5;
    b.v_px = roi.y + centroids.at<double>(i, 1) + 0.5;
    b.pixels = area;
    b.box = {roi.x + stats.at<int>(i, cv::CC_STAT_LEFT), roi.y + stats.at<int>(i, cv::CC_STAT_TOP),
             stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT)};
    blobs.push_back(b);
  }
  return blobs;
}

// The perception section the stack hands on as settings (its defaults when made without them).
static int minBlobPx(const BlockDetectorContext& c) {
  return c.params.settingsOrDefaults<PerceptionParams>().min_blob_px;
}

void addBuiltinDetectors(DetectorTable& table) {
  table.add({"rgb_box",
             "the reference project's RGB box: R, G in [210, 255] and B in [0, 30]",
             {},
             [](const BlockDetectorContext& c) {
               return std::make_unique<MaskDetector>(&rgbBoxMask, minBlobPx(c));
             }});
  table.add({"hsv",
             "hue 54..66 degrees, saturation >= 200/255, value >= 90/255, then a 3x3 closing: "
             "robust to exposure, rejects near-yellow distractors",
             {},
             [](const BlockDetectorContext& c) {
               return std::make_unique<MaskDetector>(&hsvMask, minBlobPx(c));
             }});
}

std::vector<Blob> detectBlobs(const CameraImage& image, const PerceptionParams& params) {
  static const DetectorTable builtins = [] {  // a constant table, made once
    DetectorTable t;
    addBuiltinDetectors(t);
    return t;
  }();
  const DetectorTable::Entry* entry = builtins.find(params.detector);
  if (!entry) throw std::invalid_argument("not a built-in detector: " + params.detector);
  const CameraParams camera;  // the built-in detectors read the frame alone
  ComponentParams part = params.params;  // its own parameters, the section as its settings
  part.setSettings(params);
  return entry->make({camera, part})->detect(image);
}

}  // namespace ab
