// Replay recording on the real simulator: keeping the trace records frames at the replay period
// with lidar sweeps, arm state and map snapshots without changing a single result of the episode,
// and the replay JSON carries them with a map encoding that decodes to the grid's cells.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/report/replay_json.hpp"
#include "sim/camera/llvmpipe_settings.hpp"
#include "sim/episode/episode.hpp"
#include "sim/scenario/load.hpp"

namespace ab {
namespace {

Scenario shortSeedRun() {
  LoadOptions options;
  options.overrides = {parseOverride("sim.max_time_s=12"), parseOverride("mapping.enabled=true")};
  return loadScenario(std::string(AB_SOURCE_DIR) + "/scenarios/reference-waypoints.yaml", options)
      .configs.front();
}

TEST(ReportReplay, RecordingFramesChangesNoResult) {
  const Scenario s = shortSeedRun();
  const EpisodeOutput plain = runEpisode(s, 0, 3, false);
  const EpisodeOutput traced = runEpisode(s, 0, 3, true);
  ASSERT_NE(plain.row.status, EpisodeStatus::Error) << plain.row.message;
  EXPECT_EQ(plain.row.seed, traced.row.seed);
  ASSERT_EQ(plain.row.metrics.size(), traced.row.metrics.size());
  for (std::size_t i = 0; i < plain.row.metrics.size(); ++i) {
    if (std::isnan(plain.row.metrics[i]))
      EXPECT_TRUE(std::isnan(traced.row.metrics[i])) << i;
    else
      EXPECT_EQ(plain.row.metrics[i], traced.row.metrics[i]) << i;
  }
  EXPECT_TRUE(plain.trace.replay.frames.empty());
}

TEST(ReportReplay, FramesSampleTheEpisodeWithLidarArmAndMaps) {
  const Scenario s = shortSeedRun();
  const EpisodeOutput out = runEpisode(s, 0, 3, true);
  const ReplayRecording& rec = out.trace.replay;
  ASSERT_GT(rec.frames.size(), 40u);  // 12 s at 0.2 s
  for (std::size_t i = 1; i < rec.frames.size(); ++i)
    EXPECT_GE(rec.frames[i].t_s - rec.frames[i - 1].t_s, rec.frame_period_s - 1e-6);
  EXPECT_GT(rec.frames.back().t_s, 11.0);
  EXPECT_GT(rec.lidar_angle_step_rad, 0.0);
  const ReplayFrame& late = rec.frames.back();
  EXPECT_FALSE(late.lidar_m.empty());
  EXPECT_EQ(late.arm_joints.size(), 8u);  // torso and seven arm joints
  EXPECT_EQ(late.grasp_state.empty(), false);
  // The robot moved, and its belief follows its truth within a metre over 12 s.
  EXPECT_GT(std::hypot(late.truth.x_m - rec.frames[0].truth.x_m,
                       late.truth.y_m - rec.frames[0].truth.y_m),
            0.5);
  EXPECT_LT(std::hypot(late.truth.x_m - late.belief.x_m, late.truth.y_m - late.belief.y_m), 1.0);
  ASSERT_GE(rec.maps.size(), 3u);  // at 0, 4 and 8 s
  for (std::size_t i = 1; i < rec.maps.size(); ++i)
    EXPECT_GE(rec.maps[i].t_s - rec.maps[i - 1].t_s, rec.map_period_s - 1e-6);
  // The map grows: more cells known at the end than at the start.
  auto known = [](const CellMap& m) {
    std::size_t n = 0;
    for (Cell c : m.cells) n += c != Cell::Unknown;
    return n;
  };
  EXPECT_GT(known(rec.maps.back().map), known(rec.maps.front().map));

  const nlohmann::json j =
      replayJson(s, out.row, drawEpisodeSetup(s, out.row.seed).blocks, out.trace);
  EXPECT_EQ(j["frames"].size(), rec.frames.size());
  EXPECT_EQ(j["route"].size(), s.mission.waypoints.size() + 1);  // the start, then each waypoint
  EXPECT_EQ(j["store"]["blocks"].size(), drawEpisodeSetup(s, out.row.seed).blocks.size());
  // The run-length tokens add up to the grid's cells, in order.
  const CellMap& last = rec.maps.back().map;
  const std::string rle = runLengthCells(last);
  std::vector<Cell> decoded;
  for (std::size_t at = 0; at < rle.size();) {
    const std::size_t comma = std::min(rle.find(',', at), rle.size());
    const std::string token = rle.substr(at, comma - at);
    const int code = std::stoi(token.substr(0, token.find(':')));
    const std::size_t count = std::stoul(token.substr(token.find(':') + 1));
    decoded.insert(decoded.end(), count, static_cast<Cell>(code));
    at = comma + 1;
  }
  EXPECT_EQ(decoded, last.cells);
}

TEST(ReportReplay, CameraFramesAreKeptOnlyWhenAskedEachOnceAndNoNewerThanTheirFrame) {
  // The waypoint route with the head camera on: the stack reads it at its 2 Hz throughout.
  LoadOptions options;
  options.overrides = {parseOverride("sim.max_time_s=8"),
                       parseOverride("robot.sensors.camera.enabled=true")};
  const Scenario s =
      loadScenario(std::string(AB_SOURCE_DIR) + "/scenarios/reference-waypoints.yaml", options)
          .configs.front();
  ASSERT_TRUE(s.robot.camera.enabled);
  applyLlvmpipeSettings();  // the camera renders with Mesa's llvmpipe, as the tool sets it up
  const EpisodeOutput plain = runEpisode(s, 0, 1, true);
  EXPECT_TRUE(plain.trace.replay.camera_frames.empty());
  TraceOptions with_camera;
  with_camera.camera_frames = true;
  const EpisodeOutput out = runTracedEpisode(s, 0, 1, with_camera);
  ASSERT_NE(out.row.status, EpisodeStatus::Error) << out.row.message;
  const ReplayRecording& rec = out.trace.replay;
  // 8 s at the camera's 2 Hz, each frame the robot saw kept once.
  ASSERT_GE(rec.camera_frames.size(), 8u);
  EXPECT_LE(rec.camera_frames.size(), 17u);
  for (std::size_t i = 1; i < rec.camera_frames.size(); ++i)
    EXPECT_GT(rec.camera_frames[i].t_s, rec.camera_frames[i - 1].t_s);
  const CameraImage& first = rec.camera_frames.front();
  EXPECT_EQ(first.width_px, s.robot.camera.width_px);
  EXPECT_EQ(first.rgb.size(), static_cast<std::size_t>(3 * first.width_px * first.height_px));
  // Every replay frame shows the newest camera frame taken by its time.
  int last = -1;
  for (const ReplayFrame& f : rec.frames) {
    EXPECT_GE(f.camera_frame, last);
    last = f.camera_frame;
    if (f.camera_frame < 0) continue;
    const std::size_t i = static_cast<std::size_t>(f.camera_frame);
    EXPECT_LE(rec.camera_frames[i].t_s, f.t_s + 1e-9);
    if (i + 1 < rec.camera_frames.size()) {
      EXPECT_GT(rec.camera_frames[i + 1].t_s, f.t_s - 1e-9);
    }
  }
  EXPECT_EQ(last, static_cast<int>(rec.camera_frames.size()) - 1);
  // Keeping them changes no result.
  ASSERT_EQ(out.row.metrics.size(), plain.row.metrics.size());
  for (std::size_t i = 0; i < out.row.metrics.size(); ++i)
    if (!std::isnan(plain.row.metrics[i])) {
      EXPECT_EQ(out.row.metrics[i], plain.row.metrics[i]) << i;
    }
}

}  // namespace
}  // namespace ab
