// The OSMesa renderer against the pinhole model: a yellow block appears where the camera model
// projects it, shelves hide blocks behind them, and the bytes do not depend on the thread.
#include <gtest/gtest.h>

#include <thread>

#include "robot/camera/head_kinematics.hpp"
#include "sim/camera/block_visibility.hpp"
#include "sim/camera/camera_renderer.hpp"
#include "sim/camera/head_camera.hpp"
#include "sim/camera/llvmpipe_settings.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

class CameraRenderTest : public ::testing::Test {
 protected:
  // Single-threaded here: gtest runs tests one after another before any renderer thread starts.
  static void SetUpTestSuite() { applyLlvmpipeSettings(); }

  static World grocery() { return loadScenario("").configs.at(0).world; }
  static Scenario scenario() { return loadScenario("").configs.at(0); }
};

// The robot in the north aisle (y = 2.4) at x = 1, looking along +x with the head tilted down:
// the reference project's block 0 at (2.620, 3.589, 0.575) stands ahead-left on the lower board.
const Pose2 kAislePose{1.0, 2.4, 0.0};
const HeadJoints kJoints{0.35, 0.0, -0.35};

TEST_F(CameraRenderTest, BlockAppearsWhereTheModelProjectsIt) {
  const Scenario s = scenario();
  const PinholeIntrinsics k = PinholeIntrinsics::fromParams(s.robot.camera);
  CameraRenderer r(k.width_px, k.height_px);
  r.loadScene(s.world, s.world.blocks);
  RenderedFrame frame;
  const Eigen::Isometry3d cam = cameraInWorld(kAislePose, kJoints);
  r.render(k, cam, frame);

  const Block& b = s.world.blocks[0];
  const auto uv = projectPoint(k, cam, {b.center_m[0], b.center_m[1], b.center_m[2]});
  ASSERT_TRUE(uv.has_value());
  const std::vector<BlockView> seen = visibleBlocks(frame);
  const BlockView* v0 = nullptr;
  for (const BlockView& v : seen) v0 = v.block == 0 ? &v : v0;
  ASSERT_NE(v0, nullptr) << "block 0 not rendered";
  EXPECT_GE(v0->pixels, 6);
  EXPECT_NEAR(v0->u_px, uv->x(), 2.0);
  EXPECT_NEAR(v0->v_px, uv->y(), 2.0);
  // The pixel under the projected centre is the block's emissive yellow.
  const int col = static_cast<int>(uv->x()), row = static_cast<int>(uv->y());
  const std::uint8_t* p = &frame.rgba[4 * (row * k.width_px + col)];
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 255);
  EXPECT_EQ(p[2], 0);
  EXPECT_EQ(p[3], 1);  // block id 0 + 1
}

TEST_F(CameraRenderTest, ShelvesHideBlocksOfOtherAisles) {
  const Scenario s = scenario();
  const PinholeIntrinsics k = PinholeIntrinsics::fromParams(s.robot.camera);
  CameraRenderer r(k.width_px, k.height_px);
  r.loadScene(s.world, s.world.blocks);
  RenderedFrame frame;
  // In the north aisle looking -y, straight at the middle island's back-to-back pair: block 3 at
  // (-1.330, -4.053) and block 4 at (2.341, -3.533) stand two aisles further south.
  const Pose2 facing_south{1.0, 2.4, -1.5707963267948966};
  r.render(k, cameraInWorld(facing_south, kJoints), frame);
  for (const BlockView& v : visibleBlocks(frame)) {
    EXPECT_NE(v.block, 3);
    EXPECT_NE(v.block, 4);
  }
  // Without the store's shelves, block 4 is in view from there.
  World open = s.world;
  open.shelves.clear();
  open.items.clear();
  r.loadScene(open, s.world.blocks);
  r.render(k, cameraInWorld(facing_south, kJoints), frame);
  bool seen4 = false;
  for (const BlockView& v : visibleBlocks(frame)) seen4 = seen4 || v.block == 4;
  EXPECT_TRUE(seen4);
}

TEST_F(CameraRenderTest, SameBytesFromTwoRenderersInTwoThreads) {
  const Scenario s = scenario();
  const PinholeIntrinsics k = PinholeIntrinsics::fromParams(s.robot.camera);
  const Eigen::Isometry3d cam = cameraInWorld(kAislePose, kJoints);
  auto renderOnce = [&](RenderedFrame& out) {
    CameraRenderer r(k.width_px, k.height_px);
    r.loadScene(s.world, s.world.blocks);
    for (int i = 0; i < 20; ++i) r.render(k, cam, out);  // reuse, as across an episode
  };
  RenderedFrame serial, a, b;
  renderOnce(serial);
  std::thread ta([&] { renderOnce(a); }), tb([&] { renderOnce(b); });
  ta.join();
  tb.join();
  EXPECT_EQ(a.rgba, serial.rgba);
  EXPECT_EQ(b.rgba, serial.rgba);
}

// A frame keeps its image after later renders (the renderer hands storage over instead of
// copying), even with another renderer of the same thread in between, and a reused frame gets
// the same bytes as a fresh one.
TEST_F(CameraRenderTest, FramesKeepTheirBytesAcrossLaterRenders) {
  const Scenario s = scenario();
  const PinholeIntrinsics k = PinholeIntrinsics::fromParams(s.robot.camera);
  const Eigen::Isometry3d cam_a = cameraInWorld(kAislePose, kJoints);
  const Eigen::Isometry3d cam_b = cameraInWorld(Pose2{1.0, 2.4, -1.5707963267948966}, kJoints);
  CameraRenderer r(k.width_px, k.height_px), other(k.width_px, k.height_px);
  r.loadScene(s.world, s.world.blocks);
  other.loadScene(s.world, {});
  RenderedFrame fa, fb, again, scratch;
  r.render(k, cam_a, fa);
  const std::vector<std::uint8_t> fa_bytes = fa.rgba;
  other.render(k, cam_a, scratch);  // no blocks: block 0's ids are absent
  r.render(k, cam_b, fb);
  r.render(k, cam_a, again);
  for (int i = 0; i < 3; ++i) r.render(k, cam_b, scratch);  // frames trade storage back and forth
  EXPECT_EQ(fa.rgba, fa_bytes);
  EXPECT_EQ(again.rgba, fa_bytes);
  EXPECT_NE(fb.rgba, fa_bytes);
  EXPECT_EQ(scratch.rgba, fb.rgba);
  ASSERT_EQ(fa.rgba.size(), static_cast<std::size_t>(4 * k.width_px * k.height_px));

  CameraRenderer fresh(k.width_px, k.height_px);
  fresh.loadScene(s.world, s.world.blocks);
  RenderedFrame ref;
  fresh.render(k, cam_b, ref);
  EXPECT_EQ(ref.rgba, fb.rgba);
}

// Capturing into a kept image gives the bytes of the by-value capture, with and without noise.
TEST_F(CameraRenderTest, CaptureIntoAKeptImageEqualsAFreshOne) {
  const Scenario s = scenario();
  const PinholeIntrinsics k = PinholeIntrinsics::fromParams(s.robot.camera);
  CameraRenderer r(k.width_px, k.height_px);
  r.loadScene(s.world, s.world.blocks);
  CameraSim params = s.robot.camera;
  params.pixel_noise_std = 4.0;
  params.exposure_gain = 1.1;
  for (const bool noise : {false, true}) {
    HeadCamera camera(r, params, noise);
    Rng rng_fresh(7), rng_kept(7);
    CameraImage kept;
    for (const Pose2& p : {kAislePose, Pose2{1.0, 2.4, -1.5707963267948966}, kAislePose}) {
      std::vector<BlockView> seen_fresh, seen_kept;
      const CameraImage fresh = camera.capture(p, 1.5, kJoints, rng_fresh, &seen_fresh);
      camera.capture(p, 1.5, kJoints, rng_kept, kept, &seen_kept);
      EXPECT_EQ(kept.rgb, fresh.rgb) << "noise " << noise;
      EXPECT_EQ(kept.width_px, fresh.width_px);
      EXPECT_EQ(kept.height_px, fresh.height_px);
      EXPECT_EQ(kept.t_s, 1.5);
      EXPECT_EQ(seen_kept.size(), seen_fresh.size());
    }
  }
}

TEST_F(CameraRenderTest, RefusesToRunWithoutTheSettings) {
  setenv("LP_NUM_THREADS", "3", 1);
  EXPECT_THROW(CameraRenderer(16, 16), std::runtime_error);
  applyLlvmpipeSettings();
  EXPECT_NO_THROW(CameraRenderer(16, 16));
}

}  // namespace
}  // namespace ab
