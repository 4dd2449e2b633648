// The built-in store's near-yellow distractors through the real head camera (OSMesa render with
// the store's exposure and pixel noise): the ten honey jars (yellow-orange, the HoneyJar PROTO's
// colour) and the two green cubes are in view and drawn, yet neither the reference project's RGB
// rule nor the HSV detector finds a blob on them. The same view with the jars painted target yellow
// does give blobs, so the view and the detectors can fail this test.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "robot/perception/blob_detector.hpp"
#include "sim/camera/head_camera.hpp"
#include "sim/camera/llvmpipe_settings.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

class VisionDistractors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { applyLlvmpipeSettings(); }
};

// Pixels where two renders of the same view differ: where the removed objects were drawn.
int differingPixels(const CameraImage& a, const CameraImage& b) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < a.rgb.size(); i += 3)
    n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
  return n;
}

World without(const World& w, const std::string& kind) {
  World out = w;
  std::erase_if(out.items, [&](const Item& it) { return it.kind == kind; });
  return out;
}

// One noise-free and one noisy frame of `world` (no target blocks) from `base`.
struct Frames {
  CameraImage clean, noisy;
};
Frames capture(const Scenario& s, const World& world, const Pose2& base) {
  CameraRenderer renderer(s.robot.camera.width_px, s.robot.camera.height_px);
  renderer.loadScene(world, {});
  HeadCamera clean(renderer, s.robot.camera, false), noisy(renderer, s.robot.camera, true);
  Rng rng(7, Stream::Camera);
  const HeadJoints joints = headJoints(s.robot.camera);
  return {clean.capture(base, 0.0, joints, rng), noisy.capture(base, 0.0, joints, rng)};
}

int blobCount(const CameraImage& img, const char* kind, const PerceptionParams& base) {
  PerceptionParams p = base;
  p.detector = kind;
  return static_cast<int>(detectBlobs(img, p).size());
}

TEST_F(VisionDistractors, HoneyJarsAreDrawnButNoDetectorFindsThem) {
  const Scenario s = loadScenario("").configs.at(0);
  int jars = 0;
  for (const Item& it : s.world.items) {
    if (it.kind != "honey_jar") continue;
    ++jars;
    EXPECT_NEAR(it.color_rgb[0], 0.839, 1e-3);
    EXPECT_NEAR(it.color_rgb[1], 0.573, 1e-3);
    EXPECT_NEAR(it.color_rgb[2], 0.106, 1e-3);
  }
  ASSERT_EQ(jars, 10);
  // Two views: the five jars on the north island's lower board (x -0.1 .. 1.26, y 3.63), seen
  // from the aisle south of it facing +y, and the five on the middle island's upper board
  // (x -3.1 .. -1.74, y -0.37), seen from the aisle south of it facing +y.
  const Pose2 views[2] = {{0.6, 2.55, 1.5707963267948966}, {-2.4, -1.45, 1.5707963267948966}};
  for (const Pose2& base : views) {
    const std::string where = std::to_string(base.x_m) + "," + std::to_string(base.y_m);
    const Frames with = capture(s, s.world, base);
    const Frames none = capture(s, without(s.world, "honey_jar"), base);
    EXPECT_GE(differingPixels(with.clean, none.clean), 150) << where << ": jars not in view";
    for (const CameraImage* img : {&with.clean, &with.noisy}) {
      EXPECT_EQ(blobCount(*img, "rgb_box", s.perception), 0) << where;
      EXPECT_EQ(blobCount(*img, "hsv", s.perception), 0) << where;
    }
    // Control: the same jars in the targets' yellow are found by both detectors.
    World yellow = s.world;
    for (Item& it : yellow.items)
      if (it.kind == "honey_jar") it.color_rgb = {1.0, 1.0, 0.0};
    const Frames painted = capture(s, yellow, base);
    EXPECT_GE(blobCount(painted.noisy, "rgb_box", s.perception), 3) << where;
    EXPECT_GE(blobCount(painted.noisy, "hsv", s.perception), 3) << where;
  }
}

TEST_F(VisionDistractors, GreenCubesAreNotTargets) {
  const Scenario s = loadScenario("").configs.at(0);
  int cubes = 0;
  for (const Item& it : s.world.items) {
    if (it.kind != "green_cube") continue;
    ++cubes;
    for (const Block& b : s.world.blocks) {
      const double d = std::hypot(b.center_m[0] - it.center_m[0], b.center_m[1] - it.center_m[1]);
      EXPECT_GT(d, 0.1) << "a green cube stands where a target is";
    }
  }
  ASSERT_EQ(cubes, 2);
  EXPECT_EQ(s.world.blocks.size(), 10u);
  // The cube on the middle island's lower board (-0.865, 0.361) from the aisle north of it.
  const Pose2 base{-0.865, 1.35, -1.5707963267948966};
  const Frames with = capture(s, s.world, base);
  const Frames none = capture(s, without(s.world, "green_cube"), base);
  EXPECT_GE(differingPixels(with.clean, none.clean), 20) << "the green cube is not in view";
  EXPECT_EQ(blobCount(with.noisy, "rgb_box", s.perception), 0);
  EXPECT_EQ(blobCount(with.noisy, "hsv", s.perception), 0);
}

}  // namespace
}  // namespace ab
