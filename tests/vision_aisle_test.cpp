// The "must show" for vision: on the built-in store, along the reference project's aisle
// route (its true path from a real episode), the head camera and the reference detector reach
// precision
// >= 0.98 and recall >= 0.95 over visible blocks, and blocks are localised to < 5 cm with the
// true pose. The same with the odometry pose shows what drift does to the map.
#include <gtest/gtest.h>

#include <cstdio>

#include "robot/perception/blob_detector.hpp"
#include "robot/perception/block_map.hpp"
#include "sim/camera/head_camera.hpp"
#include "sim/camera/llvmpipe_settings.hpp"
#include "sim/episode/episode.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

struct VisionRun {
  DetectionTotals totals;
  double det_err_sum_m = 0.0;  // per-detection localisation error of the hits
  int det_err_n = 0;
  MapScore map;
};

// Replays the camera at 5 Hz along `truth`, localising with `belief` (same time stamps).
VisionRun replay(const Scenario& s, const std::vector<StampedPose2>& truth,
                 const std::vector<StampedPose2>& belief, const char* detector) {
  CameraRenderer renderer(s.robot.camera.width_px, s.robot.camera.height_px);
  renderer.loadScene(s.world, s.world.blocks);
  HeadCamera camera(renderer, s.robot.camera, s.robot.noise_enabled);
  PerceptionParams pp = s.perception;
  pp.detector = detector;
  const BlockLocalizer localizer(s.world, s.robot.camera, pp);
  BlockMap map(pp.fuse_radius_m);
  Rng rng(1, Stream::Camera);
  const HeadJoints joints = headJoints(s.robot.camera);
  VisionRun run;
  double next_t = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i].t_s + 1e-9 < next_t) continue;
    next_t += 1.0 / s.robot.camera.rate_hz;
    std::vector<BlockView> visible;
    const CameraImage img = camera.capture(truth[i].pose, truth[i].t_s, joints, rng, &visible);
    const std::vector<Blob> blobs = detectBlobs(img, pp);
    std::vector<ImageDetection> dets;
    for (const Blob& b : blobs) dets.push_back({b.u_px, b.v_px});
    const FrameMatch m = matchDetections(visible, dets);
    run.totals.add(m);
    std::vector<std::optional<BlockSighting>> sightings;
    for (const Blob& b : blobs) {
      sightings.push_back(localizer.locate(belief[i].pose, joints, b.u_px, b.v_px));
      if (sightings.back()) map.add(*sightings.back());
    }
    for (const auto& [d, block] : m.hits) {
      if (!sightings[static_cast<std::size_t>(d)]) continue;
      const Vec3& c = s.world.blocks[static_cast<std::size_t>(block)].center_m;
      run.det_err_sum_m +=
          (sightings[static_cast<std::size_t>(d)]->position_m - Eigen::Vector3d(c[0], c[1], c[2]))
              .norm();
      ++run.det_err_n;
    }
  }
  std::vector<Eigen::Vector3d> centres;
  for (const Block& b : s.world.blocks)
    centres.emplace_back(b.center_m[0], b.center_m[1], b.center_m[2]);
  run.map = scoreBlockMap(centres, map.positions());
  return run;
}

void print(const char* what, const VisionRun& r) {
  std::printf(
      "%s: tp %ld fp %ld fn %ld precision %.4f recall %.4f det_err %.4f m (n %d) "
      "mapped %d false %d map_err %.4f m\n",
      what, r.totals.tp, r.totals.fp, r.totals.fn, r.totals.precision(), r.totals.recall(),
      r.det_err_sum_m / std::max(1, r.det_err_n), r.det_err_n, r.map.blocks_mapped,
      r.map.false_entries, r.map.loc_err_mean_m);
}

TEST(VisionAisle, ReferenceRouteDetectsAndLocalisesBlocks) {
  applyLlvmpipeSettings();
  // The reference project's route through the store (the CI scenario's first configuration).
  const Scenario s = loadScenario(std::string(AB_SOURCE_DIR) + "/scenarios/ci.yaml").configs.at(0);
  const EpisodeOutput ep = runEpisode(s, 0, 0, true);
  ASSERT_FALSE(ep.trace.truth.empty());
  for (const char* kind : {"rgb_box", "hsv"}) {
    const VisionRun with_truth = replay(s, ep.trace.truth, ep.trace.truth, kind);
    const VisionRun with_odom = replay(s, ep.trace.truth, ep.trace.odometry, kind);
    print(std::string(kind) == "rgb_box" ? "seed, true pose" : "hsv, true pose", with_truth);
    print(std::string(kind) == "rgb_box" ? "seed, odometry pose" : "hsv, odometry pose", with_odom);
    EXPECT_GE(with_truth.totals.tp, 50);
    EXPECT_GE(with_truth.totals.precision(), 0.98);
    EXPECT_GE(with_truth.totals.recall(), 0.95);
    EXPECT_LT(with_truth.det_err_sum_m / with_truth.det_err_n, 0.05);
    EXPECT_LT(with_truth.map.loc_err_mean_m, 0.05);
    // Detection does not depend on the belief; localisation does.
    EXPECT_EQ(with_odom.totals.tp, with_truth.totals.tp);
  }
}

}  // namespace
}  // namespace ab
