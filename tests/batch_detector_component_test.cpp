// Block detectors as components: one registered in code sees every head-camera frame the stack
// reads and its blobs are what the vision columns score; a throwing one is an error row naming
// it; unknown detector names are load errors listing the registered ones.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "robot/perception/blob_detector.hpp"
#include "sim/camera/llvmpipe_settings.hpp"
#include "sim/episode/episode.hpp"
#include "sim/scenario/load.hpp"
#include "sim/score/metrics.hpp"

namespace ab {
namespace {

// The HSV detector, counting frames; with perception.params.blind = 1 it reports nothing, and
// with fail = 1 it throws on the first frame.
class Counting final : public BlockDetector {
 public:
  Counting(const BlockDetectorContext& c, int* frames)
      : hsv_(&hsvMask, c.params.settingsOrDefaults<PerceptionParams>().min_blob_px),
        blind_(c.params.get("blind") > 0.0),
        fail_(c.params.get("fail") > 0.0),
        frames_(frames) {}
  std::vector<Blob> detect(const CameraImage& frame) override {
    ++*frames_;
    if (fail_) throw std::runtime_error("lens cap on");
    return blind_ ? std::vector<Blob>{} : hsv_.detect(frame);
  }

 private:
  MaskDetector hsv_;
  bool blind_, fail_;
  int* frames_;
};

class DetectorComponent : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { applyLlvmpipeSettings(); }
  DetectorComponent() : components_(componentsWithBuiltins()) {
    components_.detectors.add(
        {"counting",
         "hsv, counting frames (test)",
         {{"blind", "", 0.0, 0.0, 1.0, "report no blob"}, {"fail", "", 0.0, 0.0, 1.0, "throw"}},
         [this](const BlockDetectorContext& c) { return std::make_unique<Counting>(c, &frames_); }});
  }
  EpisodeRow run(const std::string& perception) {
    frames_ = 0;
    LoadOptions options;
    options.components = &components_;
    const ScenarioSet set =
        loadScenarioText("base: " AB_SOURCE_DIR "/scenarios/ci.yaml\nperception:\n" + perception,
                         "t.yaml", options);
    return runEpisode(set.configs.at(0), 0, 0, false).row;
  }
  static double metric(const EpisodeRow& row, const char* name) {
    return row.metrics.at(static_cast<std::size_t>(metricIndex(name)));
  }
  Components components_;
  int frames_ = 0;
};

TEST_F(DetectorComponent, ItsBlobsAreWhatTheVisionColumnsScore) {
  const EpisodeRow builtin = run("  detector: hsv\n");
  const EpisodeRow mine = run("  detector: counting\n");
  ASSERT_EQ(builtin.status, EpisodeStatus::Ok) << builtin.message;
  ASSERT_EQ(mine.status, EpisodeStatus::Ok) << mine.message;
  EXPECT_GT(frames_, 10);
  // The same masks as the built-in hsv: the same detections, the same mapped blocks.
  for (const char* m : {"detections_tp", "detections_fp", "blocks_mapped"})
    EXPECT_EQ(metric(mine, m), metric(builtin, m)) << m;
  EXPECT_GT(metric(mine, "detections_tp"), 0.0);
  const EpisodeRow blind = run("  detector: counting\n  params: {blind: 1}\n");
  EXPECT_EQ(metric(blind, "detections_tp"), 0.0);
  EXPECT_EQ(metric(blind, "blocks_mapped"), 0.0);
}

TEST_F(DetectorComponent, AThrowingDetectorIsAnErrorRowNamingIt) {
  const EpisodeRow row = run("  detector: counting\n  params: {fail: 1}\n");
  EXPECT_EQ(row.status, EpisodeStatus::Error);
  // The built-in stack is the program that called it: the message names both.
  EXPECT_EQ(row.message, "robot program 'builtin_stack': block detector 'counting': lens cap on");
}

TEST_F(DetectorComponent, UnknownDetectorsAreLoadErrors) {
  try {
    run("  detector: yolo\n");
    FAIL() << "an unknown detector loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "perception.detector");
    EXPECT_NE(std::string(e.what()).find("registered: rgb_box, hsv, counting"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ab
