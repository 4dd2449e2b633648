// The blob detectors on hand-made images: the reference project's thresholds and components against
// a mask checked by hand, rejection of near-yellow distractors, and the HSV detector under exposure
// change and pixel noise.
#include <gtest/gtest.h>

#include <cmath>

#include "robot/perception/blob_detector.hpp"
#include "robot/rng/rng.hpp"

namespace ab {
namespace {

CameraImage blank(int w, int h, std::uint8_t grey = 120) {
  CameraImage img;
  img.width_px = w;
  img.height_px = h;
  img.rgb.assign(static_cast<std::size_t>(w) * h * 3, grey);
  return img;
}

void paint(CameraImage& img, int col, int row, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  std::uint8_t* p = img.pixel(col, row);
  p[0] = r;
  p[1] = g;
  p[2] = b;
}

TEST(RgbBoxDetector, MaskMatchesTheThresholdsCheckedByHand) {
  CameraImage img = blank(6, 2);
  // Row 0: inside at the box's corners, then one channel just outside each bound.
  paint(img, 0, 0, 255, 255, 0);
  paint(img, 1, 0, 210, 210, 30);
  paint(img, 2, 0, 209, 255, 0);
  paint(img, 3, 0, 255, 209, 0);
  paint(img, 4, 0, 255, 255, 31);
  paint(img, 5, 0, 230, 230, 15);
  // Row 1: the honey jar colours (0.9,0.78,0.14) and (0.93,0.72,0.1), an orange, a white.
  paint(img, 0, 1, 230, 199, 36);
  paint(img, 1, 1, 237, 184, 26);
  paint(img, 2, 1, 255, 140, 13);
  paint(img, 3, 1, 255, 255, 255);
  paint(img, 4, 1, 250, 240, 0);
  paint(img, 5, 1, 211, 211, 29);
  const std::uint8_t expected[2][6] = {{255, 255, 0, 0, 0, 255}, {0, 0, 0, 0, 255, 255}};
  const cv::Mat mask = rgbBoxMask(img);
  ASSERT_EQ(mask.type(), CV_8UC1);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 6; ++c) EXPECT_EQ(mask.at<std::uint8_t>(r, c), expected[r][c]) << r << c;
}

TEST(RgbBoxDetector, FourConnectedBlobsOfMoreThanFivePixels) {
  CameraImage img = blank(20, 10);
  // A 3 x 2 block at columns 2..4, rows 1..2: 6 pixels, centroid (3.5, 2.0) in pixel centres.
  for (int c = 2; c <= 4; ++c)
    for (int r = 1; r <= 2; ++r) paint(img, c, r, 255, 255, 0);
  // Five pixels in a row: one too few.
  for (int c = 10; c <= 14; ++c) paint(img, c, 1, 255, 255, 0);
  // Two 2 x 2 squares touching only at a corner: 8 pixels, but two components of 4 when
  // 4-connected, so neither counts.
  for (int c = 2; c <= 3; ++c)
    for (int r = 5; r <= 6; ++r) paint(img, c, r, 255, 255, 0);
  for (int c = 4; c <= 5; ++c)
    for (int r = 7; r <= 8; ++r) paint(img, c, r, 255, 255, 0);
  PerceptionParams p;
  const std::vector<Blob> blobs = detectBlobs(img, p);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].pixels, 6);
  EXPECT_DOUBLE_EQ(blobs[0].u_px, 3.5);
  EXPECT_DOUBLE_EQ(blobs[0].v_px, 2.0);
  const PixelBox& box = blobs[0].box;  // columns 2..4, rows 1..2
  EXPECT_EQ(box.x, 2);
  EXPECT_EQ(box.y, 1);
  EXPECT_EQ(box.width, 3);
  EXPECT_EQ(box.height, 2);
}

// A 6 x 6 patch of one colour times a shading factor, as the renderer's lit faces are.
CameraImage patch(double r, double g, double b, double factor) {
  CameraImage img = blank(16, 16, 90);
  auto byte = [factor](double c) {
    return static_cast<std::uint8_t>(std::lround(255.0 * std::min(1.0, c * factor)));
  };
  for (int c = 5; c < 11; ++c)
    for (int row = 5; row < 11; ++row) paint(img, c, row, byte(r), byte(g), byte(b));
  return img;
}

TEST(Detectors, RejectNearYellowDistractorsAtEveryShade) {
  PerceptionParams seed, hsv;
  hsv.detector = "hsv";
  // Honey jars, amber bottles and oranges of scenarios/grocery.yaml, lit 0.5 .. 1 and at +10 %
  // exposure.
  const double colours[][3] = {
      {0.9, 0.78, 0.14}, {0.93, 0.72, 0.1}, {1, 0.55, 0.05}, {0.45, 0.26, 0.05}};
  for (const auto& c : colours) {
    for (double f = 0.5; f <= 1.1001; f += 0.05) {
      EXPECT_TRUE(detectBlobs(patch(c[0], c[1], c[2], f), seed).empty()) << c[0] << " " << f;
      EXPECT_TRUE(detectBlobs(patch(c[0], c[1], c[2], f), hsv).empty()) << c[0] << " " << f;
    }
  }
}

TEST(Detectors, HsvFindsDarkenedBlocksTheSeedMisses) {
  PerceptionParams seed, hsv;
  hsv.detector = "hsv";
  const CameraImage dark = patch(1, 1, 0, 0.7);  // exposure gain 0.7: (179, 179, 0)
  EXPECT_TRUE(detectBlobs(dark, seed).empty());
  const std::vector<Blob> found = detectBlobs(dark, hsv);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_DOUBLE_EQ(found[0].u_px, 8.0);
  EXPECT_DOUBLE_EQ(found[0].v_px, 8.0);
}

TEST(Detectors, HsvKeepsOneBlobUnderPixelNoise) {
  PerceptionParams hsv;
  hsv.detector = "hsv";
  Rng rng(7, Stream::Camera);
  int single = 0;
  for (int trial = 0; trial < 50; ++trial) {
    CameraImage img = patch(1, 1, 0, 1.0);
    for (std::uint8_t& v : img.rgb)
      v = static_cast<std::uint8_t>(std::lround(std::clamp(v + 12.0 * rng.normal(), 0.0, 255.0)));
    const std::vector<Blob> found = detectBlobs(img, hsv);
    if (found.size() == 1 && std::abs(found[0].u_px - 8.0) < 0.5 &&
        std::abs(found[0].v_px - 8.0) < 0.5)
      ++single;
  }
  EXPECT_EQ(single, 50);
}

}  // namespace
}  // namespace ab
